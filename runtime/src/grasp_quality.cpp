#include "taskgrasp/runtime/grasp_quality.h"

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/expression.h"
#include "taskgrasp/quality/quality_index.h"
#include "taskgrasp/runtime/grasp_artefact.h"

#include "json_text.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

namespace taskgrasp::runtime {
namespace {

using json = nlohmann::ordered_json;

constexpr double kDifferenceStep = 1e-6;  // rad (mm for a prismatic joint): central differences
constexpr double kParallel = 1e-9;        // 1 - |cos| of two axes that count as parallel
constexpr double kInPlane = 1e-9;         // |push . axis| of a push that lies in the plane

const grammar::PatchSpec& hand_patch(const grammar::TaskSpec& task, const grammar::ContactSpec& c) {
  if (const grammar::PatchSpec* p = grammar::find_patch(task.hand.patches, c.hand_patch)) return *p;
  throw std::logic_error("unknown hand patch " + c.hand_patch);
}

// The joints between the root and `link`, nearest the root last.
std::vector<const grammar::JointSpec*> joints_to(const grammar::HandSpec& hand, std::string link) {
  std::vector<const grammar::JointSpec*> out;
  for (bool moved = true; moved;) {
    moved = false;
    for (const auto& j : hand.joints)
      if (j.child == link) {
        out.push_back(&j);
        link = j.parent;
        moved = true;
        break;
      }
  }
  return out;
}

// The common axis of every joint that carries a contact link, when they are all revolute
// about parallel axes (palm frame, at the grasp); none otherwise.
std::optional<Eigen::Vector3d> common_revolute_axis(const grammar::TaskSpec& task, const std::map<std::string, compiler::LinkPose>& poses) {
  std::optional<Eigen::Vector3d> axis;
  for (const auto& c : task.contacts)
    for (const grammar::JointSpec* j : joints_to(task.hand, hand_patch(task, c).link)) {
      if (j->type == grammar::JointType::kFixed) continue;
      if (j->type != grammar::JointType::kRevolute) return std::nullopt;
      const Eigen::Vector3d a = (poses.at(j->parent).rotation * j->axis_parent).normalized();
      if (!axis) axis = a;
      else if (!(1.0 - std::abs(a.dot(*axis)) <= kParallel)) return std::nullopt;
    }
  return axis;
}

// Where a contact's friction cone leans (GraspGeometry::tangents): the object patch's first
// direction at the contact that is not along the push (its s, else its t), else the hand
// patch's, made orthogonal to the push.
Eigen::Vector3d cone_tangent(const grammar::TaskSpec& task, const compiler::Configuration& cfg,
                             const std::map<std::string, compiler::LinkPose>& poses, const grammar::ContactSpec& c, const Eigen::Vector3d& push) {
  const auto prm = cfg.contact_params.at(c.name());
  const grammar::PatchSpec* op = grammar::find_patch(task.object.patches, c.object_patch);
  const grammar::PatchSpec& hp = hand_patch(task, c);
  const auto opatch = op->patch.restricted(c.object_s.lo, c.object_s.hi, c.object_t.lo, c.object_t.hi);
  const compiler::LinkPose& lk = poses.at(hp.link);
  const std::array<Eigen::Vector3d, 4> candidates = {
      cfg.object_rotation * opatch.derivative_u(prm[2], prm[3]), cfg.object_rotation * opatch.derivative_v(prm[2], prm[3]),
      lk.rotation * hp.patch.derivative_u(prm[0], prm[1]), lk.rotation * hp.patch.derivative_v(prm[0], prm[1])};
  for (const auto& d : candidates) {
    const Eigen::Vector3d t = d - d.dot(push) * push;
    if (t.norm() > 1e-9 * std::max(1.0, d.norm())) return t.normalized();
  }
  throw std::invalid_argument("contact " + c.name() + " has no direction along its patches: the quality indices need one");
}

// Four significant digits: the stage's line, not the artefact (which has every digit).
std::string four_digits(double x) { return grammar::format_significant(x, 4); }

}  // namespace

quality::GraspGeometry grasp_geometry(const grammar::TaskSpec& task, const compiler::Configuration& cfg, std::string* no_normal) {
  quality::GraspGeometry g;
  const auto poses = compiler::forward_kinematics(task.hand, cfg.angles);
  std::vector<std::pair<std::string, Eigen::Vector3d>> local;  // each contact's link and its point there
  std::string missing;
  for (const auto& c : task.contacts) {
    const ContactGeometry cg = contact_geometry(task, cfg, poses, c);
    const Eigen::Vector3d push = cg.normal_object.norm() > 0 ? Eigen::Vector3d(-cg.normal_object) : cg.normal_hand;
    g.points_mm.push_back(cg.point_hand);
    if (push.norm() > 0) {
      g.pushes.push_back(push.normalized());
      g.tangents.push_back(cone_tangent(task, cfg, poses, c, g.pushes.back()));
    } else if (missing.empty()) {
      missing = "contact " + c.name() + " has no normal (neither of its patches is a surface)";
    }
    const std::string& link = hand_patch(task, c).link;
    const compiler::LinkPose& lk = poses.at(link);
    local.emplace_back(link, lk.rotation.transpose() * (cg.point_hand - lk.position_mm));
  }
  const std::vector<std::string> angles = compiler::independent_angles(task.hand);
  g.jacobian_mm.setZero(3 * g.contacts(), static_cast<Eigen::Index>(angles.size()));
  for (std::size_t k = 0; k < angles.size(); ++k) {
    std::array<Eigen::MatrixXd, 2> at;  // contact points at q - h and q + h
    for (int side = 0; side < 2; ++side) {
      std::map<std::string, double> q = cfg.angles;
      q[angles[k]] += side == 0 ? -kDifferenceStep : kDifferenceStep;
      compiler::apply_couplings(task.hand, q);
      const auto moved = compiler::forward_kinematics(task.hand, q);
      at[side].resize(3, g.contacts());
      for (int c = 0; c < g.contacts(); ++c) {
        const compiler::LinkPose& lk = moved.at(local[c].first);
        at[side].col(c) = lk.position_mm + lk.rotation * local[c].second;
      }
    }
    for (int c = 0; c < g.contacts(); ++c)
      g.jacobian_mm.block<3, 1>(3 * c, static_cast<Eigen::Index>(k)) = (at[1].col(c) - at[0].col(c)) / (2.0 * kDifferenceStep);
  }
  if (!missing.empty()) {  // no pushes at all: the hull indices cannot be evaluated
    g.pushes.clear();
    g.tangents.clear();
    if (no_normal) *no_normal = missing;
  }
  if (const auto axis = common_revolute_axis(task, poses)) {
    bool in_plane = true;
    for (const auto& p : g.pushes) in_plane = in_plane && std::abs(p.dot(*axis)) <= kInPlane;
    if (in_plane) {
      Eigen::Vector3d e = *axis;
      Eigen::Index k = 0;
      e.cwiseAbs().maxCoeff(&k);
      if (e(k) < 0) e = -e;  // one sign, whatever the joints' axes say
      // The pushes are within kInPlane of the plane; made exactly orthogonal to its normal.
      for (std::size_t c = 0; c < g.pushes.size(); ++c) {
        g.pushes[c] = (g.pushes[c] - g.pushes[c].dot(e) * e).normalized();
        g.tangents[c] = e.cross(g.pushes[c]);  // the plane's own cone edge
      }
      g.plane_normal = e;
    }
  }
  return g;
}

void check_quality_criteria(const grammar::TaskSpec& task) {
  if (task.quality.criteria.empty()) return;  // every approach task: nothing to place
  const auto zero = compiler::forward_kinematics(task.hand, {});
  for (const auto& spec : task.quality.criteria) {
    const std::map<std::string, double>& params = spec.parameters;  // the defaults filled in by the grammar
    const bool hull = grammar::QualityCriterionSpec::takes_cone(spec.index);
    if (hull) {
      for (const auto& c : task.contacts) {
        const grammar::PatchSpec* op = grammar::find_patch(task.object.patches, c.object_patch);
        if (!hand_patch(task, c).patch.is_surface() && !(op && op->patch.is_surface()))
          throw grammar::SpecError(spec.where, spec.index + " needs each contact's normal, and contact " + c.name() +
                                                   " has none (neither of its patches is a surface)");
      }
      // Joints about parallel axes stay parallel whatever the angles: the zero pose decides.
      if (params.at("cone_generators") < 3 && !common_revolute_axis(task, zero))
        throw grammar::SpecError(spec.where, "cone_generators 2 is the planar cone, and no grasp of this task is planar: the joints that "
                                             "carry its contacts are not all revolute about parallel axes (a cone in space takes 3 or more)");
    }
    const double bound = quality::make_quality_index(spec.index, params)->upper_bound();
    if (spec.threshold > bound)
      throw grammar::SpecError(spec.where, "threshold " + grammar::format_number(spec.threshold) + " can never be met: " + spec.index +
                                               " is at most " + four_digits(bound) + (hull ? " (sqrt(1 + mu^2))" : ""));
  }
}

QualityReport evaluate_quality(const grammar::TaskSpec& task, const compiler::Configuration& cfg) {
  QualityReport r;
  std::string no_normal;
  const quality::GraspGeometry g = grasp_geometry(task, cfg, &no_normal);
  r.frame = quality::wrench_frame(g);
  r.accepted = true;
  double value = 0.0;
  for (const auto& spec : task.quality.criteria) {
    CriterionResult c;
    c.criterion = spec;
    const bool hull = grammar::QualityCriterionSpec::takes_cone(spec.index);
    if (hull && r.frame.dims == 3) c.criterion.parameters["cone_generators"] = 2;  // the plane's cone, as used
    if (hull && !no_normal.empty()) {
      c.reason = no_normal;
    } else if (hull && r.frame.dims == 6 && c.criterion.parameters.at("cone_generators") < 3) {
      c.reason = "cone_generators 2 is the planar cone, and this grasp is not planar (its contacts' joints are not all revolute about "
                 "parallel axes orthogonal to every contact normal)";
    } else {
      try {
        const quality::IndexValue v = quality::make_quality_index(spec.index, c.criterion.parameters)->Eval(g);
        c.value = v.value;
        c.reason = v.reason;
        c.meets_threshold = v.value >= spec.threshold;
        value += spec.weight * v.value;
      } catch (const std::runtime_error& e) {  // qhull failed on these wrenches: said, not thrown
        const std::string what = e.what();
        c.reason = what.substr(0, what.find('\n'));
      }
    }
    r.accepted = r.accepted && c.meets_threshold;
    r.criteria.push_back(std::move(c));
  }
  if (r.accepted) r.value = value;
  return r;
}

std::string quality_json(const grammar::TaskSpec& task, const QualityReport& r) {
  json j;
  j["task"] = task.name;
  j["about"] = "the task's quality criteria (thesis ch.4, Algorithm 4.2) at the solve stage's grasp, grasp.json: not the best grasp, "
               "which the optimize stage (not landed) would search the grasp manifold for";
  j["grasp"] = "grasp.json";
  j["wrench_frame"] = {{"reference_mm", json::array({r.frame.reference_mm.x(), r.frame.reference_mm.y(), r.frame.reference_mm.z()})},
                       {"rho_mm", r.frame.rho_mm},
                       {"dims", r.frame.dims},
                       {"plane_normal", r.frame.dims == 3 ? json::array({r.frame.basis(0, 2), r.frame.basis(1, 2), r.frame.basis(2, 2)})
                                                          : json(nullptr)}};
  j["combination"] = task.quality.combination == grammar::QualitySpec::Combination::kParallel ? "parallel" : "serial";
  json criteria = json::array();
  for (const auto& c : r.criteria) {
    json params = json::object();
    for (const auto& [k, v] : c.criterion.parameters) {
      if (k == "cone_generators") params[k] = static_cast<long long>(v);
      else params[k] = v;
    }
    criteria.push_back({{"index", c.criterion.index},
                        {"parameters", params},
                        {"value", c.value ? json(*c.value) : json(nullptr)},
                        {"reason", c.reason},
                        {"threshold", c.criterion.threshold},
                        {"meets_threshold", c.meets_threshold},
                        {"weight", c.criterion.weight}});
  }
  j["criteria"] = criteria;
  j["accepted"] = r.accepted;
  j["value"] = r.value ? json(*r.value) : json(nullptr);
  return detail::json_text(j);
}

std::string quality_summary(const QualityReport& r) {
  std::string s = "at the solved grasp";
  for (std::size_t k = 0; k < r.criteria.size(); ++k) {
    const CriterionResult& c = r.criteria[k];
    s += (k == 0 ? ": " : ", ") + c.criterion.index + " " + (c.value ? four_digits(*c.value) : std::string("not evaluated"));
    if (c.value && !c.meets_threshold) s += " (below its threshold " + grammar::format_number(c.criterion.threshold) + ")";
  }
  if (r.accepted) s += "; accepted, value " + four_digits(*r.value);
  else s += "; not accepted (another grasp may be: the optimize stage, which would search for one, has not landed; see quality.json)";
  return s;
}

}  // namespace taskgrasp::runtime
