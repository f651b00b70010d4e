// The approach planner (Algorithm 7.4), the wrist orientation constraint (Eqs. 6.1-6.4), the
// approach tasks and the baselines. Every returned path is re-checked independently
// (check_path, 4x finer than the planner's resolution), starts and ends at the requested
// configurations, and respects the joint limits.
#include "planner_test_support.h"

#include "taskgrasp/planner/approach_task.h"
#include "taskgrasp/planner/arm_ik.h"
#include "taskgrasp/planner/baselines.h"
#include "taskgrasp/planner/path_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>

namespace {

using namespace taskgrasp::planner;
using namespace taskgrasp::planner::testing;
using taskgrasp::grammar::SpecError;
using taskgrasp::grammar::TaskSpec;

// The planner leaves OMPL's log level to its application; for the tests, errors only (the
// baselines' "unable to sample" warnings are expected).
[[maybe_unused]] const bool kOmplErrorsOnly = (set_ompl_logging(OmplLogging::kErrors), true);

std::unique_ptr<ApproachSetup> setup(const std::string& task) {
  return make_approach(load<TaskSpec>("specs/tasks/approach/" + task + ".yaml"));
}

/// The approach task's file with plan-block keys replaced (an empty value removes the key),
/// loaded as the file itself would be: what a user who edits it gets.
TaskSpec edited(const std::string& task, const std::map<std::string, std::string>& keys) {
  const std::string path = source_path("specs/tasks/approach/" + task + ".yaml");
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    bool drop = false;
    for (const auto& [k, v] : keys) drop |= lines[i].rfind("    " + k + ":", 0) == 0;
    if (drop) {
      while (i + 1 < lines.size() && lines[i + 1].rfind("      ", 0) == 0) ++i;  // the key's nested lines
      continue;
    }
    if (lines[i].rfind("arm:", 0) == 0)  // the plan block ends here
      for (const auto& [k, v] : keys)
        if (!v.empty()) out.push_back("    " + k + ": " + v);
    out.push_back(lines[i]);
  }
  std::string text;
  for (const auto& l : out) text += l + "\n";
  taskgrasp::grammar::LoadOptions options;
  options.urdf_importer = taskgrasp::compiler::import_urdf_hand;
  return std::get<TaskSpec>(taskgrasp::grammar::load_spec_text(text, path, options).spec);
}

/// The error an edited task gives, loading or setting up its approach; "no error" if none.
std::string error_of(const std::string& task, const std::map<std::string, std::string>& keys) {
  try {
    make_approach(edited(task, keys));
  } catch (const SpecError& e) {
    return e.report();
  }
  return "no error";
}

/// The test's own re-check, independent of the planner's: 8x finer than the planner's steps.
void expect_valid_path(const ApproachSetup& s, const PlanResult& r, bool manhattan = true) {
  ASSERT_TRUE(r.solved) << r.reason;
  ASSERT_GE(r.waypoints.size(), 2u);
  PathCheckOptions o;
  o.arm_step_rad = 0.01 / 8;
  o.hand_step_rad = 0.02 / 8;
  const PathCheck chk = check_path(s.arm, s.hand, *s.model, r.waypoints, s.problem.start, s.problem.goal, o);
  EXPECT_TRUE(chk.ok) << chk.problem;
  // Endpoints exactly, limits at every waypoint (check_path tests both; assert directly too).
  EXPECT_EQ(r.waypoints.front().arm_rad, s.problem.start.arm_rad);
  EXPECT_EQ(r.waypoints.back().arm_rad, s.problem.goal.arm_rad);
  for (const auto& [k, v] : s.problem.goal.hand_rad) EXPECT_EQ(r.waypoints.back().hand_rad.at(k), v) << k;
  for (const auto& w : r.waypoints) {
    EXPECT_TRUE(s.arm.within_limits(w.arm_rad));
    const Eigen::VectorXd u = s.space->to_unit(w);
    EXPECT_GE(u.minCoeff(), -1e-12);
    EXPECT_LE(u.maxCoeff(), 1 + 1e-12);
  }
  // The thumb base never moves together with the other hand joints (Manhattan motions).
  const int t = s.space->thumb_index();
  for (std::size_t i = 0; manhattan && i + 1 < r.waypoints.size(); ++i) {
    const Eigen::VectorXd a = s.space->to_unit(r.waypoints[i]), b = s.space->to_unit(r.waypoints[i + 1]);
    Eigen::VectorXd fingers = (b - a).tail(a.size() - HandArmSpace::kArm);
    fingers(t - HandArmSpace::kArm) = 0;
    EXPECT_FALSE(std::abs(b(t) - a(t)) > 1e-12 && fingers.norm() > 1e-12) << "segment " << i << " moves thumb base and fingers";
  }
}

bool placed_by_arm(const std::string& body) { return body.rfind("hand:", 0) != 0 || body == "hand:palm"; }

TEST(ArmCollision, AgreesWithTheArmPairsOfTheFullModel) {
  // CollisionModel::arm_collision (used by SAMPLEARM) is the part of the full model's pairs
  // between bodies the arm alone places (arm links and the palm) and the scene, whatever the
  // fingers do.
  const auto s = setup("can_on_table");
  std::mt19937_64 rng(3);
  int colliding = 0;
  for (int i = 0; i < 60; ++i) {
    Configuration x;
    for (std::size_t k = 0; k < kArmJoints; ++k) {
      const auto& l = s->arm.joints()[k].limits;
      x.arm_rad[k] = std::uniform_real_distribution<double>(l.lo, l.hi)(rng);
    }
    bool arm_pair = false;
    for (const auto& p : s->model->colliding_pairs(x))
      arm_pair = arm_pair || (placed_by_arm(p.first) && placed_by_arm(p.second));
    EXPECT_EQ(s->model->arm_collision(x.arm_rad), arm_pair) << "sample " << i;
    colliding += arm_pair;
  }
  EXPECT_GT(colliding, 5);
  EXPECT_LT(colliding, 60);
  EXPECT_FALSE(s->model->arm_collision(s->problem.goal.arm_rad));
}

TEST(FingerCollision, WithArmCollisionMakesTheFullModel) {
  // in_collision(x) == arm_collision(x) || finger_collision(x), on random hand-arm
  // configurations near the goal (where the fingers meet the object and the table).
  const auto s = setup("cans_on_desk");
  std::mt19937_64 rng(5);
  int finger_only = 0;
  const Eigen::VectorXd goal = s->space->to_unit(s->problem.goal);
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd u = goal;
    for (int k = 0; k < u.size(); ++k)
      u(k) = std::clamp(u(k) + (k < HandArmSpace::kArm ? 0.05 : 1.0) * std::uniform_real_distribution<double>(-1, 1)(rng), 0.0, 1.0);
    const Configuration x = s->space->from_unit(u);
    const bool arm = s->model->arm_collision(x.arm_rad), fingers = s->model->finger_collision(x);
    EXPECT_EQ(s->model->in_collision(x), arm || fingers) << "sample " << i;
    finger_only += fingers && !arm;
  }
  EXPECT_GT(finger_only, 10);
}

TEST(WristConstraint, FramePointsAtTheTargetAndAlphaRoundTrips) {
  const Eigen::Matrix3d ref = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d p(700, -100, 600);
  for (const Eigen::Vector3d& o : {Eigen::Vector3d(300, 200, 900), Eigen::Vector3d(650, -90, 620), Eigen::Vector3d(100, 0, 100)}) {
    for (double alpha : {-2.0, -0.5, 0.0, 0.7, 3.0}) {
      const Eigen::Isometry3d T = wrist_constraint_frame(o, alpha, p, ref);
      EXPECT_LT((T.linear().col(0) - (p - o).normalized()).norm(), 1e-12);  // u towards P
      EXPECT_LT((T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
      EXPECT_LT((T.translation() - o).norm(), 1e-12);
      EXPECT_NEAR(wrist_constraint_alpha(T, p, ref), alpha > std::numbers::pi ? alpha - 2 * std::numbers::pi : alpha, 1e-9);
    }
  }
  // At the reference orientation, pointing at P already: R1 is the identity.
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.linear() = ref;
  palm.translation() = p - 100 * ref.col(0);
  EXPECT_LT((wrist_constraint_frame(palm.translation(), 0, p, ref).linear() - ref).norm(), 1e-12);
  EXPECT_NEAR(wrist_constraint_alpha(palm, p, ref), 0.0, 1e-12);
}

/// The benchmark's six approach tasks, whose goals are grasps.
const char* const kGraspTasks[] = {"can_on_table", "cans_on_desk", "can_in_box", "cans_on_shelf", "t_shape", "sphere"};
/// The shipped approach tasks: the six, their pre-grasp forms, then the narrow-passage variants.
const char* const kApproachTasks[] = {"can_on_table",          "cans_on_desk",          "can_in_box",
                                      "cans_on_shelf",         "t_shape",               "sphere",
                                      "can_on_table_pregrasp", "cans_on_desk_pregrasp", "can_in_box_pregrasp",
                                      "cans_on_shelf_pregrasp", "t_shape_pregrasp",     "sphere_pregrasp",
                                      "t_shape_cell_1",        "t_shape_cell_2",        "t_shape_cell_3"};

TEST(ApproachTask, TheLanguagesDefaultsAreThePlannersAndAreWhatItRuns) {
  // planner.yaml prints grammar::PlanBlockSpec's values as what the planner runs with: the two
  // sets of defaults must be one, and a block's values must reach the planner.
  const taskgrasp::grammar::PlanBlockSpec block;
  const PlannerParameters planner;
  EXPECT_EQ(block.rho_a, planner.rho_a);
  EXPECT_EQ(block.neighbours, planner.neighbours);
  EXPECT_EQ(block.samples, planner.samples);
  EXPECT_EQ(block.n_a, planner.n_a);
  EXPECT_EQ(block.n_h, planner.n_h);
  EXPECT_EQ(block.pmds, planner.pmds);
  EXPECT_EQ(block.seed, planner.seed);
  EXPECT_EQ(block.instances, planner.instances);
  EXPECT_EQ(block.max_time_s, planner.max_seconds);
  EXPECT_EQ(block.strategy == taskgrasp::grammar::PlanBlockSpec::Strategy::kSphere, planner.strategy == ArmStrategy::kSphere);
  TaskSpec task = load<TaskSpec>("specs/tasks/approach/sphere.yaml");
  const taskgrasp::grammar::PlanBlockSpec& b = *task.stage("plan")->plan;
  const auto setup = make_approach(task);
  EXPECT_EQ(setup->parameters.strategy, ArmStrategy::kSphere);
  EXPECT_EQ(setup->parameters.samples, b.samples);
  EXPECT_EQ(setup->parameters.rho_a, b.rho_a);
  EXPECT_EQ(setup->parameters.seed, b.seed);
  EXPECT_EQ(setup->postures_file, task.hand.postures_file);
}

TEST(ApproachTask, GraspGoalsAreNearContactAndCaged) {
  // Each of the six goals is a grasp "very close to realizing contact" (thesis sec. 1): the
  // hand within 3-4 mm of the object and free, and caged: the goal's hand carried 60 mm back
  // along the palm's -x (the same IK branch) collides, so the hand must open on the way in.
  // The straight start-goal motion collides too.
  for (const char* t : kGraspTasks) {
    SCOPED_TRACE(t);
    const auto s = setup(t);
    taskgrasp::grammar::SceneSpec bare = s->scene;
    bare.obstacles.clear();
    const CollisionModel object_only(s->arm, s->hand, bare, &s->object);
    const Configuration& goal = s->problem.goal;
    EXPECT_FALSE(s->model->in_collision(goal));
    const DistanceResult d = object_only.environment_distance(goal);
    EXPECT_EQ(d.pair.second, "object");
    EXPECT_GE(d.distance_mm, 3.0 - 1e-6);
    EXPECT_LE(d.distance_mm, 4.0);
    Eigen::Isometry3d back = s->arm.palm_pose(goal.arm_rad);
    back.translation() -= 60 * back.linear().col(0);
    bool found = false;
    for (const IkSolution& x : ArmIk(s->arm).solve_palm(back)) {
      if (x.branch != s->goal_ik_branch) continue;
      Configuration b = goal;
      b.arm_rad = x.q_rad;
      EXPECT_FALSE(check_path(s->arm, s->hand, *s->model, {goal, b}, goal, b).ok);
      found = true;
    }
    EXPECT_TRUE(found) << "no IK solution on the goal's branch 60 mm back";
    EXPECT_FALSE(check_path(s->arm, s->hand, *s->model, {s->problem.start, goal}, s->problem.start, goal).ok);
  }
}

TEST(ApproachTask, GoalFromPalmPoseIsReachableAndFree) {
  for (const char* t : kApproachTasks) {
    const auto s = setup(t);
    EXPECT_EQ(s->goal_source, "palm pose") << t;
    EXPECT_FALSE(s->model->in_collision(s->problem.start)) << t;
    EXPECT_FALSE(s->model->in_collision(s->problem.goal)) << t;
    EXPECT_TRUE(s->arm.within_limits(s->problem.goal.arm_rad)) << t;
    EXPECT_EQ(s->space->dims(), 19) << t;  // 6 + 13
  }
}

TEST(ApproachTask, GoalFromAGraspArtefact) {
  // The pre-grasp task: retreated 50 mm, its open hand clears the can (a wrap's would not).
  const TaskSpec task = edited("can_on_table_pregrasp", {{"goal", ""}});
  EXPECT_THROW(make_approach(task), SpecError);  // neither goal nor grasp
  // The palm pose of the task's goal, as a grasp artefact's object-in-palm pose.
  const auto reference = setup("can_on_table_pregrasp");
  GraspGoal g;
  g.hand_rad = reference->problem.goal.hand_rad;
  const Eigen::Isometry3d palm_world = to_isometry(reference->scene.arm_base) * reference->arm.palm_pose(reference->problem.goal.arm_rad);
  g.object_in_palm = palm_world.inverse() * to_isometry(reference->scene.object_pose);
  {
    const auto exact = make_approach(edited("can_on_table_pregrasp", {{"goal", "{retreat: 0}"}}), g);  // the grasp itself
    EXPECT_EQ(exact->goal_source, "grasp.json");
    const Eigen::Isometry3d at = to_isometry(exact->scene.arm_base) * exact->arm.palm_pose(exact->problem.goal.arm_rad);
    EXPECT_LT((at.translation() - palm_world.translation()).norm(), 1e-6);
  }
  const auto s = make_approach(task, g);
  EXPECT_EQ(s->goal_source, "grasp.json");
  // Retreated 50 mm along the palm's -x.
  const Eigen::Isometry3d got = to_isometry(s->scene.arm_base) * s->arm.palm_pose(s->problem.goal.arm_rad);
  EXPECT_LT((got.translation() - (palm_world.translation() - 50 * palm_world.linear().col(0))).norm(), 1e-6);
  EXPECT_LT((got.linear() - palm_world.linear()).norm(), 1e-9);
}

TEST(ApproachTask, AnObstacleThroughTheObjectOrTheArmBaseIsASceneMistake) {
  // The can stands on the table top (z = 500) 1 mm above it; resting on it, or 0.5 mm into it
  // (a rounded number), is a scene; 2 mm into it is a sunk can, and a box through the arm's
  // base a box that cannot be there. Both were planned around before, as if they were not.
  const auto with = [](double can_z, std::optional<taskgrasp::grammar::GeometrySpec> extra = std::nullopt) {
    TaskSpec t = load<TaskSpec>("specs/tasks/approach/can_on_table.yaml");
    t.scene->object_pose.position_mm.z() = can_z;
    if (extra) t.scene->obstacles.push_back(*extra);
    return t;
  };
  EXPECT_NO_THROW(make_approach(with(500)));
  EXPECT_NO_THROW(make_approach(with(499.5)));
  const auto message = [](const TaskSpec& t) {
    try {
      make_approach(t);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(with(498)).find("error: obstacle:1 passes into the object 'can' (deeper than 1 mm): an obstacle may touch it, "
                                    "not overlap it"),
            std::string::npos)
      << message(with(498));
  taskgrasp::grammar::GeometrySpec box;
  box.shape = taskgrasp::grammar::GeometrySpec::Shape::kBox;
  box.size_mm = {150, 150, 100};
  box.pose.position_mm = {0, 0, 50};
  const TaskSpec through_base = with(501, box);
  EXPECT_NE(message(through_base).find("obstacle:" + std::to_string(through_base.scene->obstacles.size() - 1) + " passes into the arm's base"),
            std::string::npos)
      << message(through_base);
  // Both at once: both told, the object's first.
  try {
    make_approach(with(498, box));
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_NE(e.message().find("passes into the object 'can'"), std::string::npos) << e.report();
    ASSERT_EQ(e.more().size(), 1u) << e.report();
    EXPECT_NE(e.more()[0].message().find("passes into the arm's base"), std::string::npos) << e.report();
  }
}

TEST(ApproachTask, AGoalThatAUnitsSlipPutsOutOfPlaceAsksAboutTheUnits) {
  // can_on_table's can at (700, 0, 501) mm, written in metres under length: mm, and in
  // millimetres under length: m: at the arm's base, and 1000 times too far.
  const auto error_at = [](double scale) {
    TaskSpec t = load<TaskSpec>("specs/tasks/approach/can_on_table.yaml");
    t.scene->object_pose.position_mm *= scale;
    try {
      make_approach(t);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string near = error_at(1e-3), far = error_at(1e3);
  EXPECT_NE(near.find("; the object is 0.861 mm from the arm's base: is the scene in the units it declares?"), std::string::npos) << near;
  EXPECT_NE(far.find("out of the arm's reach (no IK solution within limits); it is "), std::string::npos) << far;
  EXPECT_NE(far.find("mm from the arm's base, which reaches at most 1511 mm: is the scene in the units it declares?"), std::string::npos)
      << far;
}

TEST(ApproachTask, BadBlocksAreSpecErrorsAtTheirValues) {
  const std::string file = source_path("specs/tasks/approach/can_on_table.yaml");
  const std::string arm6 = "[0, 0, 0, 0, 0, 0]";
  // Edited keys move to the end of the block, in the order goal, postures, start: `start` at line
  // 35 after the goal's three lines, `goal` at 33 after `start`, 32 when both are edited.
  const auto at = [&](int line, int col, const std::string& message) {
    return file + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: " + message;
  };
  // Found by the grammar (so `taskgrasp validate` reports them too), each at its value.
  EXPECT_EQ(error_of("can_on_table", {{"start", "{arm: [0, 0, 0]}"}}),
            at(35, 18, "plan.start.arm must list the arm's 6 joint angles, not 3"));
  EXPECT_EQ(error_of("can_on_table", {{"start", "{arm: " + arm6 + ", hand: {index.mcp.flexon: 3}}"}}),
            at(35, 45, "hand 'sah' has no angle 'index.mcp.flexon' (did you mean 'index.mcp.flexion'?)"));
  EXPECT_EQ(error_of("can_on_table", {{"start", "{hand: {thumb.base: 120}}"}}),
            at(35, 32, "plan.start.hand.thumb.base is 120 deg, outside its limits [0 deg, 90 deg]"));
  EXPECT_EQ(error_of("can_on_table", {{"start", "{hand: {index.pip: \"0.5 rad\"}}"}, {"goal", "{hand: {}, plam: {}}"}}),
            at(32, 22, "unknown key 'plam' in plan.goal (did you mean 'palm'?)"));
  EXPECT_EQ(error_of("can_on_table", {{"goal", "{hand: {}, palm: {rpy: [1, 2]}}"}}), at(33, 34, "rpy must be [roll, pitch, yaw]"));
  EXPECT_EQ(error_of("can_on_table", {{"goal", "{hand: {index.pip: 20}}"}}),
            at(33, 18, "plan.goal.hand needs `palm` (the palm's pose in the object frame) or `arm` (joint angles)"));
  EXPECT_EQ(error_of("can_on_table", {{"goal", "{arm: " + arm6 + ", palm: {}}"}}),
            at(33, 43, "plan.goal gives both `arm` and `palm`; give one (over a base's goal, write the other as null: `palm: null`)"));
  EXPECT_EQ(error_of("can_on_table", {{"postures", "missing.csv"}}),
            at(36, 15, "no posture file 'missing.csv' beside this file (a relative path is relative to it)"));
  // Found by the plan stage (the arm's URDF limits, its reach, collisions), at the value too.
  EXPECT_EQ(error_of("can_on_table", {{"start", "{arm: [0, 0, 0, 0, 200, 0]}"}}),
            at(35, 18, "plan.start.arm is outside the arm's joint limits: joint_5 is 200 deg, its limits [-115, 140] deg"));
  EXPECT_EQ(error_of("can_on_table", {{"goal", "{hand: {}, palm: {position: [5000, 0, 0]}}"}}),
            at(33, 28, "plan.goal: the palm pose is out of the arm's reach (no IK solution within limits); it is 5722 mm from the "
                       "arm's base, which reaches at most 1511 mm"));
  // Arm angles in collision: the goal's as the start's, never a limit of a search that has not begun.
  EXPECT_EQ(error_of("can_on_table", {{"goal", "{arm: [-40, 0, 140, 0, 0, 0]}"}}),
            at(33, 17, "plan.goal is in collision (arm:link_2 / arm:link_4)"));
  EXPECT_EQ(error_of("can_on_table", {{"start", "{arm: [-40, 0, 140, 0, 0, 0]}"}}),
            at(35, 18, "plan.start is in collision (arm:link_2 / arm:link_4)"));
  EXPECT_NE(error_of("can_on_table", {{"goal", "{hand: {}, palm: {position: [0, 0, 0]}}"}})
                .find(":33:28: error: plan.goal: every IK solution of the palm pose is in collision"),
            std::string::npos);
  TaskSpec no_arm = load<TaskSpec>("specs/tasks/approach/can_on_table.yaml");
  no_arm.arm.reset();
  EXPECT_THROW(make_approach(no_arm), SpecError);
  // Without `postures:` in the block, the hand's set is used; a hand without one is an error.
  TaskSpec no_postures = load<TaskSpec>("specs/tasks/approach/can_on_table.yaml");
  no_postures.hand.postures_file.clear();
  for (auto& s : no_postures.stages)
    if (s.plan) s.plan->postures_file.clear();
  try {
    make_approach(no_postures);
    ADD_FAILURE() << "planned without a posture set";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.report(), at(28, 5, "the plan stage needs a posture set: `postures:` in the plan block or in hand 'sah'"));
  }
}

TEST(ApproachTask, PlanBlockValuesTakeTheFilesUnitsAndUnitStrings) {
  // 0.5 rad written as a unit string is the same angle as 28.6479... deg in the file's units.
  const TaskSpec a = edited("can_on_table", {{"start", "{hand: {index.pip: \"0.5 rad\"}}"}});
  const TaskSpec b = edited("can_on_table", {{"start", "{hand: {index.pip: 28.64788975654116}}"}});
  const auto& sa = a.stage("plan")->plan->start->hand_rad;
  ASSERT_TRUE(sa.count("index.pip"));
  EXPECT_DOUBLE_EQ(sa.at("index.pip"), 0.5);
  EXPECT_NEAR(b.stage("plan")->plan->start->hand_rad.at("index.pip"), 0.5, 1e-15);
  // A follower (index.dip follows index.pip) is recomputed: naming it warns and is ignored.
  const TaskSpec c = edited("can_on_table", {{"start", "{hand: {index.dip: 10}}"}});
  EXPECT_FALSE(c.stage("plan")->plan->start->hand_rad.count("index.dip"));
}

void expect_same_path(const PlanResult& a, const PlanResult& b) {
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    EXPECT_EQ(a.waypoints[i].arm_rad, b.waypoints[i].arm_rad) << "waypoint " << i;
    EXPECT_EQ(a.waypoints[i].hand_rad, b.waypoints[i].hand_rad) << "waypoint " << i;
  }
}

TEST(ApproachPlanner, CanOnTableLinearIsValidAndDeterministic) {
  // With the lift nodes (which solve this task before any sample) and without them (the
  // sampled roadmap).
  const auto s = setup("can_on_table");
  for (const double lift : {s->parameters.lift_mm, 0.0}) {
    SCOPED_TRACE("lift_mm " + std::to_string(lift));
    PlannerParameters p = s->parameters;
    p.max_seconds = 20;
    p.lift_mm = lift;
    const PlanResult a = plan_approach(*s->space, &*s->pmds, s->problem, p);
    expect_valid_path(*s, a);
    EXPECT_EQ(a.stats.samples == 0, lift > 0.0);
    const PlanResult b = plan_approach(*s->space, &*s->pmds, s->problem, p);
    ASSERT_TRUE(b.solved);
    EXPECT_EQ(a.stats.samples, b.stats.samples);
    EXPECT_EQ(a.stats.prm_nodes, b.stats.prm_nodes);
    EXPECT_EQ(a.stats.collision_checks, b.stats.collision_checks);
    expect_same_path(a, b);
  }
}

TEST(ApproachPlanner, PortfolioReturnsItsBestInstanceAsThatInstanceAloneWould) {
  // PlannerParameters::instances: the answer is the path of the instance that found one after
  // the fewest draws (ties: the lower index), exactly as that instance finds it alone, whatever
  // the threads' timing; unless instance 0 is done within its solo_draws, when the other never
  // starts. Close races: the two instances alone draw 58 / 50 (shelf, seed 27), 62 / 72 (shelf,
  // 23), 21 / 21 (box, 16: a tie, instance 0 wins), 18 / 17 (box, 12) and 7 / 8 (box, 4). Each
  // is run with no solo draws (the race alone) and with 32 (the box's are then instance 0's).
  std::set<int> winners;
  for (const auto& [task, seed] : std::vector<std::pair<std::string, unsigned>>{
           {"cans_on_shelf_pregrasp", 27}, {"cans_on_shelf_pregrasp", 23}, {"can_in_box_pregrasp", 16},
           {"can_in_box_pregrasp", 12}, {"can_in_box_pregrasp", 4}}) {
    const auto s = setup(task);
    std::vector<PlanResult> alone;
    for (int k = 0; k < 2; ++k) {
      PlannerParameters q = s->parameters;
      q.instances = 1;
      q.seed = instance_seed(seed, k);
      alone.push_back(plan_approach(*s->space, &*s->pmds, s->problem, q));
      ASSERT_TRUE(alone.back().solved) << task << " seed " << seed << " instance " << k;
    }
    EXPECT_EQ(instance_seed(seed, 0), seed);
    for (const long solo : {0L, 32L}) {
      SCOPED_TRACE(task + " seed " + std::to_string(seed) + " solo_draws " + std::to_string(solo));
      PlannerParameters p = s->parameters;
      p.seed = seed;
      p.instances = 2;
      p.solo_draws = solo;
      const PlanResult both = plan_approach(*s->space, &*s->pmds, s->problem, p);
      expect_valid_path(*s, both);
      ASSERT_EQ(both.stats.instances, 2);
      const long d0 = alone[0].stats.draws, d1 = alone[1].stats.draws;
      const int expected = d0 <= solo || d0 <= d1 ? 0 : 1;
      ASSERT_EQ(both.stats.winner, expected) << "draws alone: " << d0 << " / " << d1;
      winners.insert(both.stats.winner);
      const PlanResult& w = alone[static_cast<std::size_t>(expected)];
      EXPECT_EQ(both.stats.draws, w.stats.draws);
      EXPECT_EQ(both.stats.samples, w.stats.samples);
      EXPECT_EQ(both.stats.collision_checks, w.stats.collision_checks);
      EXPECT_EQ(both.stats.prm_nodes, w.stats.prm_nodes);
      expect_same_path(both, w);
      EXPECT_GE(both.stats.all_samples, both.stats.samples);
      if (d0 <= solo) {
        EXPECT_EQ(both.stats.all_samples, both.stats.samples) << "the other instance never started";
      }
    }
  }
  EXPECT_EQ(winners, (std::set<int>{0, 1})) << "these seeds exercise both instances winning";
}

TEST(PathCheck, AnswerDoesNotDependOnTheThreads) {
  // The straight start-goal motions of the scenes collide somewhere along them; one, two and
  // eight threads report the same first collision, and agree on a free path too.
  for (const char* task : {"can_in_box", "cans_on_shelf", "sphere"}) {
    SCOPED_TRACE(task);
    const auto s = setup(task);
    const std::vector<Configuration> straight{s->problem.start, s->problem.goal};
    PathCheckOptions o;
    o.threads = 1;
    const PathCheck one = check_path(s->arm, s->hand, *s->model, straight, s->problem.start, s->problem.goal, o);
    ASSERT_FALSE(one.ok);
    for (int threads : {2, 8}) {
      o.threads = threads;
      const PathCheck many = check_path(s->arm, s->hand, *s->model, straight, s->problem.start, s->problem.goal, o);
      EXPECT_EQ(many.ok, one.ok);
      EXPECT_EQ(many.problem, one.problem);
      EXPECT_EQ(many.failing_segment, one.failing_segment);
      EXPECT_EQ(many.configurations, one.configurations);
    }
  }
  const auto s = setup("can_on_table");
  PlannerParameters p = s->parameters;
  const PlanResult r = plan_approach(*s->space, &*s->pmds, s->problem, p);
  ASSERT_TRUE(r.solved);
  PathCheckOptions o;
  o.threads = 1;
  const PathCheck one = check_path(s->arm, s->hand, *s->model, r.waypoints, s->problem.start, s->problem.goal, o);
  o.threads = 2;
  const PathCheck two = check_path(s->arm, s->hand, *s->model, r.waypoints, s->problem.start, s->problem.goal, o);
  EXPECT_TRUE(one.ok);
  EXPECT_TRUE(two.ok);
  EXPECT_EQ(one.configurations, two.configurations);
}

TEST(ApproachPlanner, CanInBoxNeedsARoadmap) {
  // The straight motion collides here (the thumb passes the box's near wall), so the path
  // comes from sampled hypercubes: several seeds, each re-checked.
  const auto s = setup("can_in_box");
  EXPECT_FALSE(check_path(s->arm, s->hand, *s->model, {s->problem.start, s->problem.goal}, s->problem.start, s->problem.goal).ok);
  for (unsigned seed : {1u, 2u, 3u}) {
    PlannerParameters p = s->parameters;
    p.seed = seed;
    p.max_seconds = 20;
    const PlanResult r = plan_approach(*s->space, &*s->pmds, s->problem, p);
    expect_valid_path(*s, r);
    EXPECT_GT(r.stats.samples, 0);
    EXPECT_GT(r.stats.prm_nodes, 2);
    long used = 0;
    for (const auto& [k, v] : r.stats.pmds_used) {
      if (k != 0) { EXPECT_GE(k, p.pmds); }  // 0: the segment's own hand posture (segment_posture_first)
      EXPECT_LE(k, p.max_pmds);
      used += v;
    }
    EXPECT_EQ(used, r.stats.prm_nodes - 2);
  }
}

TEST(ApproachPlanner, LiftNodesJoinTheDesksEndsBeforeAnySample) {
  // On the desk the lift's transfer passes (the can's top cleared): x_i, its raised chain, the
  // two open-hand configurations, x_f's chain and x_f make the path, and no hypercube is drawn.
  const auto s = setup("cans_on_desk");
  PlannerParameters p = s->parameters;
  p.instances = 1;
  const PlanResult lifted = plan_approach(*s->space, &*s->pmds, s->problem, p);
  expect_valid_path(*s, lifted);
  ASSERT_GT(lifted.stats.lift_mm, 0.0);
  EXPECT_EQ(lifted.stats.samples, 0);
  const long levels = std::lround(lifted.stats.lift_mm / p.lift_step_mm);
  EXPECT_EQ(lifted.stats.prm_nodes, 2 + 2 * levels + 2);
  // Without it the same task needs the roadmap.
  p.lift_mm = 0.0;
  const PlanResult sampled = plan_approach(*s->space, &*s->pmds, s->problem, p);
  expect_valid_path(*s, sampled);
  EXPECT_EQ(sampled.stats.lift_mm, 0.0);
  EXPECT_GT(sampled.stats.samples, 0);
}

/// The task planned by one instance with its lift (not found, or not tried) and without it:
/// the same samples, roadmap and path; returns the checks the lift's tests added.
long expect_plan_as_without_the_lift(const std::string& task) {
  const auto s = setup(task);
  PlannerParameters p = s->parameters;
  p.instances = 1;
  const PlanResult with = plan_approach(*s->space, &*s->pmds, s->problem, p);
  p.lift_mm = 0.0;
  const PlanResult without = plan_approach(*s->space, &*s->pmds, s->problem, p);
  expect_valid_path(*s, with);
  EXPECT_EQ(with.stats.lift_mm, 0.0);
  EXPECT_EQ(with.stats.samples, without.stats.samples);
  EXPECT_EQ(with.stats.prm_nodes, without.stats.prm_nodes);
  expect_same_path(with, without);
  return with.stats.collision_checks - without.stats.collision_checks;
}

TEST(ApproachPlanner, AFailedLiftLeavesTheRoadmapAsWithoutIt) {
  // In the box the open fingers meet the box's wall at every height: the lift's motions are
  // tested, but none of its nodes joins the roadmap, so the search is the one without it.
  EXPECT_GT(expect_plan_as_without_the_lift("can_in_box"), 10);
}

TEST(ApproachPlanner, AnOpenGoalIsLeftToTheSamples) {
  // The pre-grasp's open hand can back out along the palm's -x, so the goal is not caged
  // (lift_cage_mm) and the lift is not tried, only the cage test's few checks.
  const long added = expect_plan_as_without_the_lift("can_on_table_pregrasp");
  EXPECT_GT(added, 0);
  EXPECT_LE(added, 10);
}

TEST(ApproachPlanner, SphereStrategyFindsValidPaths) {
  // SPHERE sampling (Alg. 7.1 through the arm's IK) on the can-in-box task; the sphere scene
  // itself is in the benchmark.
  const auto s = setup("can_in_box");
  PlannerParameters p = s->parameters;
  p.strategy = ArmStrategy::kSphere;
  p.max_seconds = 20;
  const PlanResult r = plan_approach(*s->space, &*s->pmds, s->problem, p);
  expect_valid_path(*s, r);
}

TEST(ApproachPlanner, EveryShippedTaskIsSolvedOnSeveralSeeds) {
  // The six approach tasks and the narrow-passage variants, with their own parameters (the
  // benchmark runs 100 seeds each); the cluttered ones (shelf, sphere) need the component
  // connection and expansion of approach_planner.h. A generous time limit: sanitizer builds
  // run ~10x slower.
  for (const char* task : kApproachTasks) {
    const auto s = setup(task);
    for (unsigned seed : {1u, 2u}) {
      SCOPED_TRACE(std::string(task) + " seed " + std::to_string(seed));
      PlannerParameters p = s->parameters;
      p.seed = seed;
      p.max_seconds = 120;
      const PlanResult r = plan_approach(*s->space, &*s->pmds, s->problem, p);
      expect_valid_path(*s, r);
    }
  }
}

TEST(HandArmSpace, CoarseSegmentTestChecksOnlyItsFirstPoints) {
  // The straight start-goal motion of can_in_box collides; a test of no interior point cannot
  // see it, the full test does, and a coarse test is never stricter than the full one.
  const auto s = setup("can_in_box");
  const Eigen::VectorXd a = s->space->to_unit(s->problem.start), b = s->space->to_unit(s->problem.goal);
  EXPECT_FALSE(s->space->segment_valid(a, b));
  EXPECT_TRUE(s->space->segment_valid(a, b, 0));
  s->space->reset_checks();
  s->space->segment_valid(a, b, 3);
  EXPECT_LE(s->space->checks(), 3);
}

TEST(HandArmSpace, ResumedSegmentTestsAddUpToTheFullOne) {
  // [0, 3) then [3, end) checks each interior point once, as the full test does; and the
  // colliding start-goal motion of can_in_box collides in one of the two parts.
  const auto s = setup("can_in_box");
  const Eigen::VectorXd a = s->space->to_unit(s->problem.start), b = s->space->to_unit(s->problem.goal);
  Eigen::VectorXd near = a;
  near.head(HandArmSpace::kArm) += 0.1 * (b - a).head(HandArmSpace::kArm);  // a short free arm motion
  int count = 0;
  s->space->reset_checks();
  ASSERT_TRUE(s->space->segment_points_valid(a, near, 0, -1, &count));
  ASSERT_GT(count, 3);
  EXPECT_EQ(s->space->checks(), count);
  s->space->reset_checks();
  EXPECT_TRUE(s->space->segment_points_valid(a, near, 0, 3));
  EXPECT_EQ(s->space->checks(), 3);
  EXPECT_TRUE(s->space->segment_points_valid(a, near, 3, -1));
  EXPECT_EQ(s->space->checks(), count);
  bool complete = true;
  EXPECT_TRUE(s->space->manhattan_points_valid(a, near, ManhattanOrder::kStraight, 0, 3, &complete));
  EXPECT_FALSE(complete);
  EXPECT_TRUE(s->space->manhattan_points_valid(a, near, ManhattanOrder::kStraight, 3, count, &complete));
  EXPECT_TRUE(complete);
  EXPECT_FALSE(s->space->segment_points_valid(a, b, 0, 3) && s->space->segment_points_valid(a, b, 3, -1));
}

/// A lazy check and its fallback, for one seed: plans with `knob` at 0 (the coarsest) and at
/// -1 (full resolution); both paths must pass the independent re-check, and the full run must
/// never fall back. Returns the coarse run's fallback count `counter`.
long coarse_then_full(const ApproachSetup& s, unsigned seed, int PlannerParameters::*knob, long PlanStats::*counter) {
  PlannerParameters p = s.parameters;
  p.seed = seed;
  p.max_seconds = 120;
  p.*knob = 0;
  const PlanResult coarse = plan_approach(*s.space, &*s.pmds, s.problem, p);
  expect_valid_path(s, coarse);
  p.*knob = -1;
  const PlanResult full = plan_approach(*s.space, &*s.pmds, s.problem, p);
  expect_valid_path(s, full);
  EXPECT_EQ(full.stats.*counter, 0);
  return coarse.stats.*counter;
}

TEST(ApproachPlanner, LazyEdgesAreCheckedInFullBeforeAPathUsesThem) {
  // With the coarsest edge test (no interior point at connection time), colliding edges enter
  // the roadmap; the full-resolution check of the A* path's edges must catch them, and the
  // returned paths still pass the independent re-check. Eager edges are never rejected late.
  const auto s = setup("can_in_box");
  long rejected = 0;
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    rejected += coarse_then_full(*s, seed, &PlannerParameters::lazy_edge_points, &PlanStats::lazy_edges_rejected);
  }
  EXPECT_GT(rejected, 0);
}

TEST(ApproachPlanner, LazySmoothingFallsBackToFullSmoothingWhenItsPathCollides) {
  // With the coarsest smoothing (no interior point of a shortcut checked), some smoothed paths
  // collide; the re-check must catch them, the path is smoothed again in full, and every
  // returned path passes the independent re-check. The baselines smooth the same way.
  const auto s = setup("can_in_box");  // every seed falls back there (the shelf took 66 s under ASan)
  long rejected = 0, baseline_rejected = 0;
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    rejected += coarse_then_full(*s, seed, &PlannerParameters::smoothing_points, &PlanStats::lazy_smoothing_rejected);
    const PlanResult rrt = plan_baseline(*s->space, s->problem, {.seed = seed, .max_seconds = 120.0, .manhattan = true, .smoothing_points = 0});
    expect_valid_path(*s, rrt);
    baseline_rejected += rrt.stats.lazy_smoothing_rejected;
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(baseline_rejected, 0);
}

TEST(ApproachPlanner, RejectsCollidingEndpoints) {
  const auto s = setup("can_on_table");
  ApproachProblem bad = s->problem;
  bad.goal.arm_rad = {0, 1.9, 1.2, 0, 0, 0};  // folded into the table
  if (!s->model->in_collision(bad.goal)) GTEST_SKIP() << "pose unexpectedly free";
  const PlanResult r = plan_approach(*s->space, &*s->pmds, bad, s->parameters);
  EXPECT_FALSE(r.solved);
  EXPECT_NE(r.reason.find("goal configuration is in collision"), std::string::npos);
}

TEST(Baselines, TwoRrtConnectRunsSideBySideReturnTheFirstSolution) {
  // The baseline on two threads (as the PMD planner's portfolio): the first run to solve stops
  // the other; its path is re-checked like any other. The pre-grasp task: RRTConnect at OMPL's
  // default range needs seconds for the grasp goal under the sanitizers, past the 10 s limit.
  const auto s = setup("can_on_table_pregrasp");
  const PlanResult r = plan_baseline(*s->space, s->problem, {.seed = 3, .instances = 2});
  expect_valid_path(*s, r, false);
  EXPECT_EQ(r.stats.instances, 2);
  EXPECT_TRUE(r.stats.winner == 0 || r.stats.winner == 1);
  EXPECT_GE(r.stats.all_collision_checks, r.stats.collision_checks);
}

TEST(Baselines, RrtConnectAndPrmPathsAreValid) {
  // The pre-grasp task, as above: each run has 10 s, also under the sanitizers.
  const auto s = setup("can_in_box_pregrasp");
  const PlanResult rrt = plan_baseline(*s->space, s->problem, {});
  expect_valid_path(*s, rrt, false);  // its straight segments move the thumb base with the fingers
  const PlanResult rrt2 = plan_baseline(*s->space, s->problem, {});
  EXPECT_EQ(rrt.stats.samples, rrt2.stats.samples);  // RRTConnect is repeatable for a seed
  // Under the Manhattan motions the thumb base moves alone on the returned path, corners
  // included, and the path passes the re-check.
  const PlanResult manhattan = plan_baseline(*s->space, s->problem, {.manhattan = true});
  expect_valid_path(*s, manhattan);
  EXPECT_GT(manhattan.waypoints.size(), rrt.waypoints.size());
  const PlanResult prm = plan_baseline(*s->space, s->problem, {.which = Baseline::kPrm, .max_seconds = 5.0});
  if (prm.solved) {
    PathCheckOptions o;
    EXPECT_TRUE(check_path(s->arm, s->hand, *s->model, prm.waypoints, s->problem.start, s->problem.goal, o).ok);
  }
}

}  // namespace
