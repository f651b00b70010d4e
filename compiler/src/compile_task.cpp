#include "taskgrasp/compiler/compile_task.h"

#include "taskgrasp/compiler/kinematics.h"
#include "taskgrasp/grammar/diagnostics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace taskgrasp::compiler {
namespace {

using grammar::JointType;
using grammar::SpecError;
using Vec3 = Eigen::Vector3d;
using P = Polynomial;

constexpr const char* kAxes[3] = {"x", "y", "z"};
constexpr const char* kColumns[3] = {"c", "d", "e"};

/// A vector whose components are polynomials.
struct PVec {
  std::array<P, 3> c;
  P dot(const PVec& o) const { return c[0] * o.c[0] + c[1] * o.c[1] + c[2] * o.c[2]; }
  PVec operator+(const PVec& o) const { return {{c[0] + o.c[0], c[1] + o.c[1], c[2] + o.c[2]}}; }
  PVec operator-(const PVec& o) const { return {{c[0] - o.c[0], c[1] - o.c[1], c[2] - o.c[2]}}; }
  PVec cross(const PVec& o) const {
    return {{c[1] * o.c[2] - c[2] * o.c[1], c[2] * o.c[0] - c[0] * o.c[2], c[0] * o.c[1] - c[1] * o.c[0]}};
  }
  static PVec constant(const Vec3& v) { return {{P::constant(v[0]), P::constant(v[1]), P::constant(v[2])}}; }
};

/// Pose of a link as polynomials: variables for moving links, constants for the palm.
struct PPose {
  std::array<PVec, 3> col;  ///< columns c, d, e of R
  PVec r;
  PVec rotate(const Vec3& v) const {  // R v
    PVec out;
    for (int i = 0; i < 3; ++i) out.c[static_cast<std::size_t>(i)] = col[0].c[static_cast<std::size_t>(i)] * v[0] + col[1].c[static_cast<std::size_t>(i)] * v[1] + col[2].c[static_cast<std::size_t>(i)] * v[2];
    return out;
  }
  PVec rotate(const PVec& v) const {
    PVec out;
    for (std::size_t i = 0; i < 3; ++i) out.c[i] = col[0].c[i] * v.c[0] + col[1].c[i] * v.c[1] + col[2].c[i] * v.c[2];
    return out;
  }
};

Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

/// Range of cos(q - mid) or of cos/sin over q in [lo, hi] (sampled at extremes and critical points).
Interval trig_range(double lo, double hi, bool sine) {
  auto f = [&](double q) { return sine ? std::sin(q) : std::cos(q); };
  Interval r{std::min(f(lo), f(hi)), std::max(f(lo), f(hi))};
  const double start = sine ? std::numbers::pi / 2 : 0.0;
  for (int k = -4; k <= 4; ++k) {
    const double q = start + k * std::numbers::pi;
    if (q > lo && q < hi) r = hull(r, {f(q), f(q)});
  }
  return r;
}

/// A unit vector orthogonal to `u`, chosen deterministically and stably: from the basis vector
/// least aligned with u, ties (within 1e-9, so rounding noise cannot flip the choice) to the lower axis.
Vec3 orthogonal_unit(const Vec3& u) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(u[i]) < std::abs(u[k]) - 1e-9) k = i;
  const Vec3 e = Vec3::Unit(k);
  return (e - e.dot(u) * u).normalized();
}

class Builder {
 public:
  Builder(const grammar::TaskSpec& task, const CompileOptions& options, const Configuration* at)
      : task_(task), hand_(task.hand), at_(at) {
    sys_.task = task.name;
    sys_.spec_hash = options.spec_hash;
    sys_.tool_version = options.tool_version;
    sys_.form = Form::kOriginal;
    if (at_) poses_ = forward_kinematics(hand_, at_->angles);
  }

  CompiledSystem build() {
    select_links();
    compute_reach();
    for (const auto& l : links_) add_link(l);
    add_link(kObjectLink);
    for (const auto& j : hand_.joints)
      if (in_system(j.child)) add_joint(j);
    for (const auto& j : hand_.joints)
      if (in_system(j.child)) add_limits(j);
    for (const auto& c : hand_.couplings) add_coupling(c);
    for (const auto& c : task_.contacts) add_contact(c);
    CompiledSystem out;
    out.system = std::move(sys_);
    if (at_) out.point = std::move(values_);
    out.links = links_;
    return out;
  }

 private:
  // ---- bookkeeping ---------------------------------------------------------------------------
  bool in_system(const std::string& link) const { return std::find(links_.begin(), links_.end(), link) != links_.end(); }

  int var(const std::string& name, Interval range, double value) {
    const int i = sys_.add_variable(name, range);
    values_.push_back(value);
    return i;
  }
  void eq(const std::string& tag, const std::string& origin, P poly) {
    Equation e;
    e.kind = Equation::Kind::kPolynomial;
    e.tag = tag;
    e.origin = origin;
    e.poly = std::move(poly);
    sys_.equations.push_back(std::move(e));
  }
  void eq3(const std::string& tag, const std::string& origin, const PVec& v) {
    for (std::size_t k = 0; k < 3; ++k) eq(tag + "." + kAxes[k], origin, v.c[k]);
  }
  PVec vec_vars(const std::string& prefix, const std::array<Interval, 3>& ranges, const Vec3& value) {
    PVec out;
    for (std::size_t k = 0; k < 3; ++k)
      out.c[k] = P::variable(var(prefix + "." + kAxes[k], ranges[k], value[static_cast<int>(k)]));
    return out;
  }
  static std::array<Interval, 3> unit_box() { return {Interval{-1, 1}, Interval{-1, 1}, Interval{-1, 1}}; }

  const grammar::JointSpec* joint_of(const std::string& child) const {
    for (const auto& j : hand_.joints)
      if (j.child == child) return &j;
    return nullptr;
  }

  // ---- which links ---------------------------------------------------------------------------
  void select_links() {
    std::set<std::string> needed;
    for (const auto& c : task_.contacts) {
      const grammar::PatchSpec* p = hand_patch(c.hand_patch);
      for (std::string l = p->link; l != hand_.root;) {
        needed.insert(l);
        l = joint_of(l)->parent;
      }
    }
    for (const auto& l : hand_.links) {
      if (l.name == kObjectLink) throw SpecError(l.where, std::string("a hand link may not be named '") + kObjectLink + "'");
      if (needed.count(l.name)) links_.push_back(l.name);
    }
  }

  const grammar::PatchSpec* hand_patch(const std::string& name) const {
    for (const auto& p : hand_.patches)
      if (p.name == name) return &p;
    throw std::logic_error("unknown hand patch " + name);
  }
  const grammar::PatchSpec* object_patch(const std::string& name) const {
    for (const auto& p : task_.object.patches)
      if (p.name == name) return &p;
    throw std::logic_error("unknown object patch " + name);
  }

  /// Boxes bounding every hand link origin (whole hand, so ranges do not depend on the contacts).
  void compute_reach() {
    reach_[hand_.root] = {Interval{0, 0}, Interval{0, 0}, Interval{0, 0}};
    bool progress = true;
    while (progress) {
      progress = false;
      for (const auto& j : hand_.joints) {
        if (reach_.count(j.child) || !reach_.count(j.parent)) continue;
        const auto& pr = reach_[j.parent];
        double len = j.point_mm.norm();
        if (j.type == JointType::kPrismatic) len += std::max(std::abs(j.angles[0].limits.lo), std::abs(j.angles[0].limits.hi));
        std::array<Interval, 3> box;
        for (std::size_t k = 0; k < 3; ++k) {
          if (j.parent == hand_.root && j.type != JointType::kPrismatic) box[k] = {j.point_mm[static_cast<int>(k)], j.point_mm[static_cast<int>(k)]};
          else box[k] = {pr[k].lo - len, pr[k].hi + len};
        }
        reach_[j.child] = box;
        progress = true;
      }
    }
    // Everything a hand patch can reach, then the object origin within max |o| of it.
    std::array<Interval, 3> all = reach_[hand_.root];
    for (const auto& p : hand_.patches) {
      const double ext = p.patch.max_control_norm();
      for (std::size_t k = 0; k < 3; ++k) all[k] = hull(all[k], {reach_[p.link][k].lo - ext, reach_[p.link][k].hi + ext});
    }
    double obj = 0.0;
    for (const auto& p : task_.object.patches) obj = std::max(obj, p.patch.max_control_norm());
    for (std::size_t k = 0; k < 3; ++k) reach_[kObjectLink][k] = {all[k].lo - obj, all[k].hi + obj};
  }

  LinkPose pose_at(const std::string& link) const {
    if (!at_) return {};
    if (link == kObjectLink) return {at_->object_rotation, at_->object_position_mm};
    return poses_.at(link);
  }

  // ---- links (3.4-3.7) -----------------------------------------------------------------------
  void add_link(const std::string& l) {
    const LinkPose at = pose_at(l);
    PPose p;
    for (std::size_t k = 0; k < 3; ++k)
      p.r.c[k] = P::variable(var(l + ".r." + kAxes[k], reach_[l][k], at.position_mm[static_cast<int>(k)]));
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 3; ++k)
        p.col[c].c[k] = P::variable(var(l + ".R." + kColumns[c] + "." + kAxes[k], {-1, 1}, at.rotation(static_cast<int>(k), static_cast<int>(c))));
    pose_[l] = p;
    eq("link.unit_c[" + l + "]", "3.4", p.col[0].dot(p.col[0]) - P::constant(1));
    eq("link.unit_d[" + l + "]", "3.5", p.col[1].dot(p.col[1]) - P::constant(1));
    eq("link.orthogonal[" + l + "]", "3.6", p.col[0].dot(p.col[1]));
    eq3("link.cross[" + l + "]", "3.7", p.col[0].cross(p.col[1]) - p.col[2]);
  }

  PPose pose_of(const std::string& link) const {
    if (link == hand_.root) {
      PPose p;
      for (std::size_t c = 0; c < 3; ++c) p.col[c] = PVec::constant(Eigen::Matrix3d::Identity().col(static_cast<int>(c)));
      p.r = PVec::constant(Vec3::Zero());
      return p;
    }
    return pose_.at(link);
  }
  Eigen::Matrix3d rotation_at(const std::string& link) const { return pose_at(link).rotation; }

  // ---- joints (3.8-3.11) ---------------------------------------------------------------------
  void add_joint(const grammar::JointSpec& j) {
    const PPose a = pose_of(j.parent), b = pose_of(j.child);
    const std::string n = "[" + j.name + "]";
    switch (j.type) {
      case JointType::kRevolute:
        eq3("joint.point" + n, "3.8", a.r + a.rotate(j.point_mm) - b.r);
        eq3("joint.axis" + n, "3.9", a.rotate(j.axis_parent) - b.rotate(j.axis_child));
        sys_.redundant += 1;  // one of the three alignment components is implied (§3.4.2)
        break;
      case JointType::kUniversal:
        eq3("joint.point" + n, "3.10", a.r + a.rotate(j.point_mm) - b.r);
        eq("joint.orthogonal" + n, "3.11", a.rotate(j.axis_parent).dot(b.rotate(j.axis_child)));
        break;
      case JointType::kPrismatic:
      case JointType::kFixed: {
        PVec offset = PVec::constant(j.point_mm);
        if (j.type == JointType::kPrismatic) {
          const auto& lim = j.angles[0].limits;
          const double d = at_ ? at_->angles.count(j.angles[0].name) ? at_->angles.at(j.angles[0].name) : 0.0 : 0.0;
          const P dv = P::variable(var(j.angles[0].name + ".d", {lim.lo, lim.hi}, d));
          for (std::size_t k = 0; k < 3; ++k) offset.c[k] += dv * j.axis_parent[static_cast<int>(k)];
        }
        eq3("joint.point" + n, "3.8", a.r + a.rotate(offset) - b.r);
        for (std::size_t c = 0; c < 2; ++c)
          eq3("joint.frame" + n + "." + kColumns[c], "3.9", a.rotate(Vec3(j.reference.col(static_cast<int>(c)))) - b.col[c]);
        sys_.redundant += 3;  // two equal unit columns fix 3 dof with 6 equations
        break;
      }
    }
  }

  // ---- joint limits (3.12-3.14) --------------------------------------------------------------
  /// c = (R_parent a) . (R_child b) = cos(q - mid), with c in [cos alpha, 1].
  void add_limit(const grammar::JointSpec& j, const grammar::JointAngleSpec& angle, const Vec3& a, const Vec3& b) {
    const double mid = 0.5 * (angle.limits.lo + angle.limits.hi);
    const double alpha = 0.5 * (angle.limits.hi - angle.limits.lo);
    const std::string n = angle.name;
    const PPose pa = pose_of(j.parent), pb = pose_of(j.child);
    const Vec3 a_at = rotation_at(j.parent) * a, b_at = rotation_at(j.child) * b;
    const PVec av = vec_vars(n + ".lim.a", unit_box(), a_at);
    const PVec bv = vec_vars(n + ".lim.b", unit_box(), b_at);
    const int c = var(n + ".lim.cos", {std::cos(alpha), 1.0}, a_at.dot(b_at));
    (void)mid;
    eq3("limit.a[" + n + "]", "3.13", pa.rotate(a) - av);
    eq3("limit.b[" + n + "]", "3.14", pb.rotate(b) - bv);
    eq("limit.cos[" + n + "]", "3.12", av.dot(bv) - P::variable(c));
  }

  void add_limits(const grammar::JointSpec& j) {
    if (j.type == JointType::kRevolute && j.angles[0].limited) {
      const auto& ang = j.angles[0];
      const double mid = 0.5 * (ang.limits.lo + ang.limits.hi);
      const Vec3 a = orthogonal_unit(j.axis_parent);
      const Vec3 b = j.reference.transpose() * axis_rotation(j.axis_parent, -mid) * a;
      add_limit(j, ang, a, b);
    } else if (j.type == JointType::kUniversal) {
      const Vec3 w = j.reference * j.axis_child;  // v in the parent frame at zero angles
      {
        const auto& ang = j.angles[0];
        const double mid = 0.5 * (ang.limits.lo + ang.limits.hi);
        add_limit(j, ang, axis_rotation(j.axis_parent, mid) * w, j.axis_child);
      }
      {
        const auto& ang = j.angles[1];
        const double mid = 0.5 * (ang.limits.lo + ang.limits.hi);
        const Vec3 z = j.reference.transpose() * j.axis_parent;  // u in the child frame at zero angles
        add_limit(j, ang, j.axis_parent, axis_rotation(j.axis_child, -mid) * z);
      }
    }
  }

  // ---- couplings (§3.4.1: equal sines and cosines) -------------------------------------------
  struct Trig {
    P cos, sin;
  };
  /// cos(q - shift) and sin(q - shift) of a revolute joint angle as new variables.
  Trig trig(const grammar::JointSpec& j, double shift, const grammar::SourceLocation& where) {
    if (j.type != JointType::kRevolute)
      throw SpecError(where, "couplings are supported between revolute joint angles only ('" + j.name + "' is " + to_string(j.type) + ")");
    const std::string n = j.angles[0].name;
    const Vec3 a = orthogonal_unit(j.axis_parent);
    const Vec3 ap = j.axis_parent.cross(a);
    const Vec3 b = j.reference.transpose() * axis_rotation(j.axis_parent, -shift) * a;
    const PPose pa = pose_of(j.parent), pb = pose_of(j.child);
    const Vec3 a_at = rotation_at(j.parent) * a, ap_at = rotation_at(j.parent) * ap, b_at = rotation_at(j.child) * b;
    const PVec av = vec_vars(n + ".cpl.a", unit_box(), a_at);
    const PVec apv = vec_vars(n + ".cpl.ap", unit_box(), ap_at);
    const PVec bv = vec_vars(n + ".cpl.b", unit_box(), b_at);
    const auto& lim = j.angles[0].limits;
    const bool limited = j.angles[0].limited;
    const P c = P::variable(var(n + ".cpl.cos", limited ? trig_range(lim.lo - shift, lim.hi - shift, false) : Interval{-1, 1}, a_at.dot(b_at)));
    const P s = P::variable(var(n + ".cpl.sin", limited ? trig_range(lim.lo - shift, lim.hi - shift, true) : Interval{-1, 1}, ap_at.dot(b_at)));
    eq3("coupling.a[" + n + "]", "3.13", pa.rotate(a) - av);
    eq3("coupling.ap[" + n + "]", "3.13", pa.rotate(ap) - apv);
    eq3("coupling.b[" + n + "]", "3.14", pb.rotate(b) - bv);
    eq("coupling.cos[" + n + "]", "3.12", av.dot(bv) - c);
    eq("coupling.sin[" + n + "]", "3.12", apv.dot(bv) - s);
    return {c, s};
  }

  const grammar::JointSpec* joint_of_angle(const std::string& angle) const {
    for (const auto& j : hand_.joints)
      for (const auto& a : j.angles)
        if (a.name == angle) return &j;
    return nullptr;
  }

  void add_coupling(const grammar::CouplingSpec& c) {
    const grammar::JointSpec* lead = joint_of_angle(c.leader);
    const grammar::JointSpec* follow = joint_of_angle(c.follower);
    if (!in_system(lead->child) || !in_system(follow->child)) return;  // finger in no loop
    if (c.ratio != 1.0 && c.ratio != -1.0)
      throw SpecError(c.where, "coupling ratio " + std::to_string(c.ratio) + " cannot be written with sines and cosines; only 1 and -1 are supported");
    const Trig tl = trig(*lead, 0.0, c.where);
    const Trig tf = trig(*follow, c.offset, c.where);  // follower angle minus offset
    eq("coupling.equal_cos[" + c.follower + "]", "3.4.1", tf.cos - tl.cos);
    eq("coupling.equal_sin[" + c.follower + "]", "3.4.1", tf.sin - tl.sin * c.ratio);
    sys_.redundant += 1;  // equal cosines and sines on the unit circle fix one angle
  }

  // ---- contacts (3.15-3.25) ------------------------------------------------------------------
  std::array<Interval, 3> bounds_of(const grammar::BezierPatch& p) const {
    const auto b = p.control_bounds();
    return {Interval{b[0].x(), b[1].x()}, Interval{b[0].y(), b[1].y()}, Interval{b[0].z(), b[1].z()}};
  }

  void bernstein_eqs(const std::string& tag, const std::string& origin, const PVec& target,
                     const grammar::BezierPatch& patch, int a, int b) {
    for (int k = 0; k < 3; ++k) {
      const grammar::BernsteinPoly f = patch.component(k);
      const std::string t = tag + "." + kAxes[k];
      if (patch.is_point()) {
        eq(t, origin, target.c[static_cast<std::size_t>(k)] - P::constant(f.coefficients[0]));
        continue;
      }
      Equation e;
      e.kind = Equation::Kind::kBernstein;
      e.tag = t;
      e.origin = origin;
      e.target = target.c[static_cast<std::size_t>(k)].terms().begin()->first.front().first;
      e.a = a;
      e.b = patch.is_surface() ? b : -1;
      e.f = f;
      if (patch.degree_u() == 0) {  // a curve along v: reparametrise as a curve in its own parameter
        e.f.degree_u = patch.degree_v();
        e.f.degree_v = 0;
        e.a = b;
      }
      sys_.equations.push_back(std::move(e));
    }
  }

  void add_contact(const grammar::ContactSpec& c) {
    const grammar::PatchSpec& hp = *hand_patch(c.hand_patch);
    const grammar::PatchSpec& op = *object_patch(c.object_patch);
    const grammar::BezierPatch hpatch = hp.patch;
    const grammar::BezierPatch opatch = op.patch.restricted(c.object_s.lo, c.object_s.hi, c.object_t.lo, c.object_t.hi);
    const std::string n = "contact[" + c.name() + "]";
    const std::string tag_n = "[" + c.name() + "]";
    const PPose pk = pose_of(hp.link), pn = pose_of(kObjectLink);
    std::array<double, 4> uvst{0.5, 0.5, 0.5, 0.5};
    if (at_) {
      auto it = at_->contact_params.find(c.name());
      if (it != at_->contact_params.end()) uvst = it->second;
    }
    const double u0 = uvst[0], v0 = uvst[1], s0 = uvst[2], t0 = uvst[3];
    // Parameters: only those the patch depends on.
    const int u = hpatch.degree_u() > 0 ? var(n + ".u", {0, 1}, u0) : -1;
    const int v = hpatch.degree_v() > 0 ? var(n + ".v", {0, 1}, v0) : -1;
    const int s = opatch.degree_u() > 0 ? var(n + ".s", {0, 1}, s0) : -1;
    const int t = opatch.degree_v() > 0 ? var(n + ".t", {0, 1}, t0) : -1;
    const PVec h = vec_vars(n + ".h", bounds_of(hpatch), hpatch.evaluate(u0, v0));
    const PVec o = vec_vars(n + ".o", bounds_of(opatch), opatch.evaluate(s0, t0));
    eq3("contact.point" + tag_n, "3.15", pk.r + pk.rotate(h) - pn.r - pn.rotate(o));
    bernstein_eqs("contact.hand_patch" + tag_n, "3.17", h, hpatch, u, v);
    bernstein_eqs("contact.object_patch" + tag_n, "3.18", o, opatch, s, t);
    if (!hpatch.is_surface() || !opatch.is_surface()) return;  // normals only between surfaces
    const grammar::BezierPatch hn = hpatch.normal_patch(), on = opatch.normal_patch();
    const Vec3 m_at = hpatch.normal(u0, v0), n_at = opatch.normal(s0, t0);
    const PVec m = vec_vars(n + ".m", bounds_of(hn), m_at);
    const PVec nn = vec_vars(n + ".n", bounds_of(on), n_at);
    const PVec mh = vec_vars(n + ".mhat", unit_box(), m_at.normalized());
    const PVec nh = vec_vars(n + ".nhat", unit_box(), n_at.normalized());
    const P mu = P::variable(var(n + ".mu", {0, hn.max_control_norm()}, m_at.norm()));
    const P nu = P::variable(var(n + ".nu", {0, on.max_control_norm()}, n_at.norm()));
    eq3("contact.normal" + tag_n, "3.16", pk.rotate(mh) + pn.rotate(nh));
    sys_.redundant += 1;  // opposite unit normals: one component implied (§3.4.2)
    eq("contact.hand_norm" + tag_n, "3.20", mu * mu - m.dot(m));
    eq("contact.object_norm" + tag_n, "3.21", nu * nu - nn.dot(nn));
    PVec mum, nun;
    for (std::size_t k = 0; k < 3; ++k) {
      mum.c[k] = mu * mh.c[k];
      nun.c[k] = nu * nh.c[k];
    }
    eq3("contact.hand_unit" + tag_n, "3.22", m - mum);
    eq3("contact.object_unit" + tag_n, "3.23", nn - nun);
    bernstein_eqs("contact.hand_normal" + tag_n, "3.24", m, hn, u, v);
    bernstein_eqs("contact.object_normal" + tag_n, "3.25", nn, on, s, t);
  }

  const grammar::TaskSpec& task_;
  const grammar::HandSpec& hand_;
  const Configuration* at_;
  std::map<std::string, LinkPose> poses_;
  System sys_;
  std::vector<double> values_;
  std::vector<std::string> links_;
  std::map<std::string, std::array<Interval, 3>> reach_;
  std::map<std::string, PPose> pose_;
};

}  // namespace

CompiledSystem build_system(const grammar::TaskSpec& task, const CompileOptions& options, const Configuration* at) {
  return Builder(task, options, at).build();
}

std::vector<double> values_at(const grammar::TaskSpec& task, const CompileOptions& options, const Configuration& at) {
  return *Builder(task, options, &at).build().point;
}

}  // namespace taskgrasp::compiler
