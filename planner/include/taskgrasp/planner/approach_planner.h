// The approach-path planner of thesis Algorithm 7.4 (with Algorithms 7.1-7.3), on OMPL's
// infrastructure: states of an ompl::base::RealVectorStateSpace over the normalised hand-arm
// space (hand_arm_space.h), validity through its StateValidityChecker (the FCL model), nearest
// neighbours with ompl::NearestNeighborsGNAT, smoothing with ompl::geometric::PathSimplifier
// (its reduceVertices and shortcutPath, under the Manhattan motion validator, seeded).
//
// Deterministic for a seed: each instance (PlannerParameters::instances) runs on one thread
// with its own std::mt19937_64, neighbour lists sorted by (distance, node id), the simplifier's
// RNG seeded from the same seed; the portfolio's answer is chosen by samples, not by timing.
// Only max_seconds (wall clock) can change the outcome, and only by stopping it.
//
// The algorithm, as implemented:
//  - ADJUSTSIZE: at iteration k the half-sizes are rho * growth^(k-1) (rho_b for LINEAR in
//    normalised units; rho_x, rho_alpha for SPHERE).
//  - VANDERCORPUT: 2^m + 1 hypercube centres d = j / 2^m on the arm segment, m = max_cubes_log2
//    (a fixed grid, so that d_i and d_f stay on it and the boxes grow after a bounded number of
//    samples), visited as 0, 1, 1/2, 1/4, 3/4, ...;
//    UPDATESEQUENCE keeps only centres in [d_i, d_f] (the furthest centre reached by x_i's
//    component and the nearest reached by x_f's; when d_i >= d_f, the components overlap along
//    the segment and every centre is kept).
//  - SAMPLEARM (Alg. 7.1): LINEAR, the point of the segment plus RAND(6, [-rho_b, rho_b]);
//    SPHERE, the palm position of that point plus RAND(3, [-rho_x, rho_x]), the angle alpha
//    about u plus RAND(1, [-rho_alpha, rho_alpha]), the palm frame of Eqs. 6.1-6.4 (u, the
//    palm's x axis, towards the point of interest P) and the IK solution nearest the segment's
//    point. Up to n_a arm configurations whose arm links are free (self-collision, and, beyond
//    the thesis, the scene: no hand sample can free those), each given to SAMPLEHAND.
//  - SAMPLEHAND (Alg. 7.2): eps in the box B_h over the thumb base and the first e PMDs,
//    e = pmds, pmds + 1, ..., max_pmds; n_h tries each; x_h = MAP(eps) clamped to the limits
//    (by default B_h is centred on the segment's hand posture, see hand_box_on_segment, and
//    eps = 0 is tried first, see segment_posture_first). Without
//    PMDs (use_pmds false): uniform over the hand's joint box.
//  - CONNECTSAMPLE (Alg. 7.3): the K nearest within the threshold |x_i - x_f|, plus x_i for
//    samples inside the hypercube B_a(x_i^a) (arm within rho_b of x_i's, or drawn from the first
//    hypercube) and x_f for those inside B_a(x_f^a); a neighbour is tried if its
//    thumb range (the thumb-base values free with every other joint fixed, explored lazily in
//    thumb_step_rad steps) meets the sample's, and not already in the sample's component; the
//    edge is the Manhattan motion (HandArmSpace::manhattan_valid), tested lazily (below).
//  - Beyond the thesis (both on by default, PlannerParameters::connect_to_ends, expand_ends):
//    each sample also tries the nearest node of x_i's and of x_f's component among its
//    end_neighbours nearest; and once the two components reach past each other along the
//    segment (d_i >= d_f), every other hypercube visit samples around a node of the smaller
//    one (Kavraki et al.'s PRM expansion; LINEAR, half-size min(rho_b, expand_rho)). Without
//    them the sphere task failed 7 seeds of 10: x_f's component stayed at ~40 nodes among
//    the posts while x_i's grew past it.
//  - Beyond the thesis (PlannerParameters::lazy_edge_points, on by default): a new edge is
//    tested at its first few bisection points only; FINDPATH tests the A* path's untested
//    edges in full first (all of them together, in rounds that double the points checked per
//    segment, so that a colliding one is found early), removing any that collides and
//    searching again. Every candidate is
//    still tested when the sample is connected (coarsely), so the components are those of
//    Alg. 7.4 but for the few edges the full test removes later (lazy_edges_rejected).
//    Hand postures tried by SAMPLEHAND and thumb-range steps check only the finger pairs
//    (HandArmSpace::hand_valid): their arm is already known free.
//  - Beyond the thesis (PlannerParameters::lift_mm, on by default): after the direct motion,
//    x_i and x_f raised along the world's vertical in steps, with a transfer between them at
//    each height (the hand opened, the arm moved, the hand closed), added to the roadmap as a
//    chain of lazy edges if every motion passes; otherwise the search starts as without it.
//    Only for a goal whose hand is caged (it cannot back out along the palm's -x).
//  - FINDPATH: A* over the roadmap, then smoothing; the result is re-checked by check_path
//    (path_check.h) at a finer resolution; a smoothed path that fails falls back to the
//    roadmap path, a roadmap edge that fails is removed and the search goes on.
//  - Beyond the thesis (PlannerParameters::smoothing_points, lazy smoothing): the smoother
//    checks the shortcuts it tries coarsely and relies on that re-check; only a smoothed path
//    that fails it is smoothed again at full resolution. Seeds 201-230, median checks: desk
//    900 -> 550, box 1286 -> 580, sphere 7390 -> 5886.
//  - The loop ends when c (samples, failed ones included, from 2) reaches `samples` (N), or at
//    max_seconds.
//  - Beyond the thesis (PlannerParameters::instances, 2 by default): independent instances on
//    their own seeds and threads; the one that joins x_i and x_f after the fewest samples wins,
//    and the others are paused while it checks its path and stopped when it returns it. They
//    start once instance 0 has drawn solo_draws samples alone (never, if it is done by then).
#pragma once

#include "taskgrasp/planner/hand_arm_space.h"
#include "taskgrasp/planner/pmd.h"

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace taskgrasp::planner {

enum class ArmStrategy { kLinear, kSphere };

/// Defaults: Table 7.1 where it gives a value (K, N, n_a, n_h; rho_a in other units), the rest
/// from two sweeps of one parameter at a time and then of combinations, on seeds 201-230 and
/// 301-340 of the six shipped tasks (`PLAN_BENCH_SET=... taskgrasp_plan_bench --first-seed 201`;
/// the benchmark reports seeds 1-100), by median collision checks and time. Against the
/// previous defaults (rho_a 0.02, growth 1.2, max_cubes_log2 5, max_pmds 5, expand_rho 0.05)
/// the median checks fell from 10395 to ~5700 on the shelf and from 13770 to ~10400 on the
/// sphere; the easy scenes changed little.
struct PlannerParameters {
  /// Initial rho_b, normalised (each joint's range is 1). Table 7.1 gives 0.001 in the thesis's
  /// units, where boxes that small waste ~20 iterations before they leave the segment.
  double rho_a = 0.04;
  /// SPHERE: initial position half-size. 30 mm beat 10 mm on sphere; 60 mm beats 30 mm (seeds
  /// 301-400, median checks 7418 -> 6245, 90 mm 6298; seeds 201-240: 6552 -> 5800).
  double rho_x_mm = 60.0;
  double rho_x_max_mm = 250.0;   ///< SPHERE: its cap (rho_b is capped at 0.5, rho_alpha at pi)
  double rho_alpha_rad = 0.15;   ///< SPHERE: initial half-size of alpha
  double growth = 1.4;           ///< ADJUSTSIZE factor per iteration
  int max_cubes_log2 = 4;        ///< at most 2^this + 1 hypercubes per iteration
  int neighbours = 10;           ///< K
  long samples = 100000;         ///< N, in draws (grammar::PlanBlockSpec::samples)
  int n_a = 10;
  int n_h = 10;
  int pmds = 2;                  ///< PMDs in the first hand box (besides the thumb base)
  /// h: PMDs in the last one. Table 7.2 went up to thumb base + 5; here over 90% of the nodes come
  /// from the segment's own posture or 2 PMDs, and 3 was better than 4 or 5.
  int max_pmds = 3;
  bool use_pmds = true;
  /// Centre B_h on the hand posture of the segment's point d (x_h^i + d (x_h^f - x_h^i): the
  /// "task motion direction" of the thesis's ref. [114], which §6.1 allows adding to E) instead
  /// of the posture data's mean; the PMDs and lambdas are the same.
  bool hand_box_on_segment = true;
  /// With hand_box_on_segment: try eps = 0 (the segment's hand posture itself) before the
  /// PMD box, counted as "0 PMDs" in PlanStats::pmds_used.
  bool segment_posture_first = true;
  /// Beyond the thesis: also try the nearest node of x_i's and of x_f's component among the
  /// end_neighbours nearest (bridging the two components, like RRT-Connect's greedy connection).
  bool connect_to_ends = true;
  int end_neighbours = 50;
  /// Beyond the thesis: when the two components overlap along the segment, every other
  /// hypercube visit samples around a node of the smaller one (PRM expansion).
  bool expand_ends = true;
  /// Beyond the thesis (lazy edge evaluation, after Bohlin and Kavraki's Lazy PRM, in a mild
  /// form): CONNECTSAMPLE checks only the first lazy_edge_points interior configurations of each
  /// Manhattan segment in bisection order, which catches most colliding edges; an edge is
  /// checked at full resolution only when it lies on an A* path x_i -> x_f, and removed if it
  /// then collides. -1: every edge at full resolution when it is made, as in Alg. 7.3.
  /// 3 was best of {0, 1, 2, 3, 5, 7, 15} on shelf and sphere (20 seeds): 1.7x faster than -1.
  int lazy_edge_points = 3;
  /// An expansion's arm half-size (normalised; LINEAR sampling, both strategies). 0.1 was
  /// chosen on the pre-grasp goals; on the grasp goals, whose hand is caged by the object, x_f's
  /// component stayed at one node for most of a sphere run at 0.1 (its expansions, around the
  /// goal, moved the arm too far to connect back). 0.04 against 0.1, one instance, seeds
  /// 301-340, median checks: shelf 17850 -> 5236, T-shape 107010 -> 3940 (success 92.5% ->
  /// 100%), sphere 31306 -> 6320; table, desk and box within 12%. Smaller is worse again on the
  /// sphere: median 0.153 s at 0.02 against 0.069 s at 0.03 (seeds 201-230), and 0.01 solved
  /// 30% of seeds 1-30. A half-size drawn log-uniformly in [0.01, 0.1] was worse too (0.147 s).
  double expand_rho = 0.04;
  /// Beyond the thesis (lift nodes, the retreat and approach along the vertical of
  /// pick-and-place planners): after the direct motion, x_i and x_f are raised along the
  /// world's z (the scenes' up) in lift_step_mm steps, up to lift_mm, each palm keeping its
  /// orientation (IK, the solution nearest the previous step); at each height a transfer
  /// between the two is tried: the hand opened (HandArmSpace::opened of x_f's: its flexions at
  /// their lower limits, its abductions and thumb base kept), the arm moved, the hand closed to
  /// x_f's. The nodes join the roadmap only if the transfer is found. Seeds 201-240, one instance, median checks: table 696 -> 355, desk 1395
  /// -> 468 (found at 20 and 140 mm); the box, the shelf, the T-shape and the sphere, where no
  /// height lets the transfer through (the open fingers meet a wall or the arm its wrist), pay
  /// 4-93 checks. 0: off.
  double lift_mm = 300.0;
  double lift_step_mm = 20.0;
  /// The lift is tried only for a caged goal: one whose palm, carried lift_cage_mm back along
  /// its -x with the goal's hand, collides. A goal the hand can leave straight back (an open
  /// pre-grasp) is left to the samples, which cost less there: with the lift, seeds 201-240,
  /// the pre-grasp tasks' median checks went from 304 to 398 (table), 582 to 653 (desk), 594 to
  /// 766 (box) and 362 to 520 (T-shape); with this test they are 308, 586, 598 and 366 (the
  /// test's own checks), and the six grasp goals, all caged, are lifted as before. 0: every
  /// goal counts as caged (no test).
  double lift_cage_mm = 20.0;
  ArmStrategy strategy = ArmStrategy::kLinear;
  unsigned seed = 1;
  double max_seconds = 10.0;
  double thumb_step_rad = 0.0872664626;  ///< 5 deg, thumb-range exploration
  bool smooth = true;
  /// Beyond the thesis (lazy smoothing): the simplifier checks each motion it tries at its
  /// first smoothing_points interior configurations per leg only (bisection order); the
  /// smoothed path is then re-checked in full (check_factor), and only if that fails is it
  /// smoothed again at full resolution (lazy_smoothing_rejected). -1: at full resolution.
  int smoothing_points = 8;
  StepOptions steps;             ///< planner's motion-check resolution
  double check_factor = 4.0;     ///< the re-check is this many times finer
  /// Beyond the thesis: a portfolio of this many instances of the planner, each on its own
  /// thread and seed (instance 0 on `seed` itself, so that 1 is the plain planner). The answer
  /// is the path of the instance that found one after the fewest samples (ties: the lowest
  /// index); the others are paused while its path is checked and stopped when it is returned.
  /// The answer depends on seed and instances, not on the threads' timing or the machine's
  /// cores. 2 on this project's 2-core target: plan times are heavy-tailed, and the median of
  /// the better of two runs is well below one run's median.
  int instances = 2;
  /// With instances > 1: instance 0 draws this many (c of Alg. 7.4) alone before the others
  /// start, so that the easy plans, done within them, pay for no second thread. 32 is above
  /// the 90th percentile of the table, desk, box and T-shape tasks' draws (7-21, seeds 1-30).
  long solo_draws = 32;
};

struct ApproachProblem {
  Configuration start;
  Configuration goal;
  /// SPHERE: the point of interest P (world frame, mm). Default: on the goal palm's x axis,
  /// 100 mm in front of the palm.
  std::optional<Eigen::Vector3d> interest_point_world;
  Eigen::Isometry3d world_base = Eigen::Isometry3d::Identity();  ///< arm base in the world
};

struct PlanStats {
  long draws = 0;            ///< c of Alg. 7.4 at the end: hypercube visits (failed ones included), from 2
  long samples = 0;          ///< hand-arm configurations drawn (every posture SAMPLEHAND tried), from 0
  long arm_samples = 0;      ///< arm configurations drawn
  long ik_failures = 0;      ///< SPHERE: poses without an IK solution
  long prm_nodes = 0;
  long prm_edges = 0;
  long collision_checks = 0;
  long iterations = 0;       ///< k
  long hypercubes = 0;       ///< hypercubes visited
  long expansions = 0;       ///< of those, centred on a node of the smaller end component
  double lift_mm = 0.0;      ///< the height of the lift nodes' transfer (PlannerParameters::lift_mm), 0 if none
  long edges_rejected_on_recheck = 0;
  long lazy_edges_rejected = 0;     ///< coarse-valid edges that collided at full resolution
  long lazy_smoothing_rejected = 0; ///< lazily smoothed paths that failed the re-check
  long connection_attempts = 0;     ///< neighbour pairs considered (different components)
  long thumb_range_rejections = 0;  ///< of those, thumb ranges disjoint
  long motion_rejections = 0;       ///< of those, the Manhattan motion collides
  double final_rho = 0.0;
  double seconds = 0.0;
  /// Time to find a solution (thesis Table 7.2's first row): until the roadmap (or tree) first
  /// joined x_i and x_f by the path that is returned (its lazy edges checked in full), before
  /// smoothing and the re-check.
  double solution_seconds = 0.0;
  double smoothing_seconds = 0.0;
  int path_nodes = 0;        ///< roadmap nodes on the last A* path (without a solution: a candidate whose edges failed their check)
  std::map<int, long> pmds_used;  ///< number of PMDs (besides the thumb base) -> nodes sampled with it
  int instances = 1;              ///< PlannerParameters::instances; the fields above are the winner's
  int winner = 0;                 ///< the instance whose path this is
  /// Samples and checks of all instances together (the work done; the losers' share depends on
  /// when they were stopped, so these two vary from run to run). `seconds` is the portfolio's.
  long all_samples = 0;
  long all_collision_checks = 0;
};

struct PlanResult {
  bool solved = false;
  std::string reason;                   ///< why not, when not solved
  std::vector<Configuration> waypoints;  ///< start ... goal, Manhattan corners included
  PlanStats stats;
};

/// The seed of instance k of a portfolio (PlannerParameters::instances): `seed` itself for
/// k = 0, a SplitMix64 mix of seed and k for the others.
unsigned instance_seed(unsigned seed, int k);

/// OMPL logs through one process-wide handler, at its INFO level by default; the planner
/// never changes it, so an application that embeds it keeps its own. An application sets it
/// once: the CLI keeps warnings and errors, the benchmark errors only.
enum class OmplLogging { kWarnings, kErrors };
void set_ompl_logging(OmplLogging level);

/// Algorithm 7.4. `pmds` may be null only with use_pmds false.
PlanResult plan_approach(const HandArmSpace& space, const MotionDirections* pmds, const ApproachProblem& problem,
                         const PlannerParameters& parameters);

/// Eqs. 6.1-6.4: the palm frame at `origin` (world) whose x axis points at P, obtained from
/// `reference` by the smallest rotation R1 = Rot(beta, n) that turns its x axis onto r = P - O,
/// then R2 = Rot(alpha, r).
Eigen::Isometry3d wrist_constraint_frame(const Eigen::Vector3d& origin, double alpha, const Eigen::Vector3d& point,
                                         const Eigen::Matrix3d& reference);
/// GETORIENTATION: the alpha of wrist_constraint_frame nearest to the orientation `palm`.
double wrist_constraint_alpha(const Eigen::Isometry3d& palm, const Eigen::Vector3d& point, const Eigen::Matrix3d& reference);

}  // namespace taskgrasp::planner
