#include "taskgrasp/quality/grasp_geometry.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace taskgrasp::quality {
namespace {

constexpr double kUnitTolerance = 1e-9;

// A unit vector orthogonal to n (unit), chosen the same way every time: n crossed with the
// coordinate axis least aligned with it.
Eigen::Vector3d orthogonal_unit(const Eigen::Vector3d& n) {
  Eigen::Index k = 0;
  n.cwiseAbs().minCoeff(&k);
  return n.cross(Eigen::Vector3d::Unit(k)).normalized();
}

// [r]x: the matrix of r x (.)
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

}  // namespace

void GraspGeometry::check() const {
  if (!pushes.empty() && pushes.size() != points_mm.size())
    throw std::invalid_argument("a grasp geometry needs one push per contact point (" + std::to_string(pushes.size()) + " pushes, " +
                                std::to_string(points_mm.size()) + " points)");
  for (const auto& p : pushes)
    if (!(std::abs(p.norm() - 1.0) <= kUnitTolerance)) throw std::invalid_argument("a contact's push must be a unit vector");
  if (!tangents.empty()) {
    if (tangents.size() != points_mm.size() || pushes.size() != points_mm.size())
      throw std::invalid_argument("a grasp geometry with tangents needs one, and a push, per contact point");
    for (std::size_t c = 0; c < tangents.size(); ++c)
      if (!(std::abs(tangents[c].norm() - 1.0) <= kUnitTolerance && std::abs(tangents[c].dot(pushes[c])) <= 1e-9))
        throw std::invalid_argument("a contact's tangent must be a unit vector orthogonal to its push");
  }
  if (jacobian_mm.rows() != 3 * contacts())
    throw std::invalid_argument("the hand Jacobian needs 3 rows per contact (" + std::to_string(jacobian_mm.rows()) + " rows, " +
                                std::to_string(contacts()) + " contacts)");
  if (plane_normal) {
    if (!(std::abs(plane_normal->norm() - 1.0) <= kUnitTolerance)) throw std::invalid_argument("a plane normal must be a unit vector");
    for (const auto& p : pushes)
      if (!(std::abs(p.dot(*plane_normal)) <= 1e-6)) throw std::invalid_argument("a planar grasp's pushes must lie in its plane");
  }
}

WrenchFrame wrench_frame(const GraspGeometry& g) {
  WrenchFrame f;
  if (g.contacts() == 0) return f;
  for (const auto& p : g.points_mm) f.reference_mm += p;
  f.reference_mm /= static_cast<double>(g.contacts());
  // A planar grasp's torques are about the plane normal: only the offsets in the plane count
  // (the contacts' heights along the normal are a freedom the planar problem does not have).
  const Eigen::Matrix3d in_plane =
      g.plane_normal ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() - *g.plane_normal * g.plane_normal->transpose()) : Eigen::Matrix3d::Identity();
  double rho = 0.0;
  for (const auto& p : g.points_mm) rho = std::max(rho, (in_plane * (p - f.reference_mm)).norm());
  f.rho_mm = rho > 0.0 ? rho : 1.0;
  if (g.plane_normal) {
    const Eigen::Vector3d e3 = *g.plane_normal;
    const Eigen::Vector3d e1 = orthogonal_unit(e3);
    f.basis.col(0) = e1;
    f.basis.col(1) = e3.cross(e1);
    f.basis.col(2) = e3;
    f.dims = 3;
  }
  return f;
}

Eigen::MatrixXd grasp_matrix(const GraspGeometry& g, const WrenchFrame& f) {
  const int k = f.force_dims();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(f.dims, k * g.contacts());
  for (int c = 0; c < g.contacts(); ++c) {
    const Eigen::Vector3d r = f.basis.transpose() * (g.points_mm[c] - f.reference_mm) / f.rho_mm;  // in the frame's axes
    if (f.dims == 6) {
      G.block<3, 3>(0, 3 * c).setIdentity();
      G.block<3, 3>(3, 3 * c) = cross_matrix(r);
    } else {  // in-plane force (f1, f2): torque about e3 is r1 f2 - r2 f1
      G.block<2, 2>(0, 2 * c).setIdentity();
      G(2, 2 * c) = -r.y();
      G(2, 2 * c + 1) = r.x();
    }
  }
  return G;
}

Eigen::MatrixXd contact_jacobian(const GraspGeometry& g, const WrenchFrame& f) {
  const int k = f.force_dims();
  Eigen::MatrixXd J(k * g.contacts(), g.jacobian_mm.cols());
  for (int c = 0; c < g.contacts(); ++c)
    J.middleRows(k * c, k) = f.basis.leftCols(k).transpose() * g.jacobian_mm.middleRows(3 * c, 3);
  return J;
}

int cone_edges(const WrenchFrame& f, int generators) { return f.dims == 6 ? generators : 2; }

Eigen::MatrixXd primitive_wrenches(const GraspGeometry& g, const WrenchFrame& f, double mu, int generators) {
  if (!(mu > 0.0)) throw std::invalid_argument("the friction coefficient must be positive");
  if (g.pushes.empty() && g.contacts() > 0) throw std::invalid_argument("the primitive wrenches need each contact's push (normal)");
  if (f.dims == 6 && generators < 3) throw std::invalid_argument("a friction cone in space needs at least 3 edges");
  const int edges = cone_edges(f, generators);
  const Eigen::MatrixXd G = grasp_matrix(g, f);
  const int k = f.force_dims();
  Eigen::MatrixXd W(f.dims, edges * g.contacts());
  for (int c = 0; c < g.contacts(); ++c) {
    const Eigen::Vector3d n = g.pushes[c];
    for (int e = 0; e < edges; ++e) {
      Eigen::Vector3d force;
      if (f.dims == 6) {
        const Eigen::Vector3d t1 = g.tangents.empty() ? orthogonal_unit(n) : g.tangents[c], t2 = n.cross(t1);
        const double a = 2.0 * std::numbers::pi * e / edges;
        force = n + mu * (std::cos(a) * t1 + std::sin(a) * t2);
      } else {
        const Eigen::Vector3d t = f.basis.col(2).cross(n);
        force = n + (e == 0 ? mu : -mu) * t;
      }
      const Eigen::VectorXd local = (f.basis.transpose() * force).head(k);
      W.col(edges * c + e) = G.middleCols(k * c, k) * local;
    }
  }
  return W;
}

}  // namespace taskgrasp::quality
