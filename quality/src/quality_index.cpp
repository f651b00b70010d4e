#include "taskgrasp/quality/quality_index.h"

#include "taskgrasp/quality/wrench_hull.h"

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace taskgrasp::quality {
namespace {

constexpr double kRankTolerance = 1e-9;  // relative to the largest singular value

std::string dims_text(int rank, int dims) { return std::to_string(rank) + " of " + std::to_string(dims) + " dimensions"; }

int rank_of(const Eigen::VectorXd& s, double scale) {
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > kRankTolerance * scale) ++r;
  return r;
}

// The wrench-hull indices share their friction cone.
class HullIndex : public QualityIndex {
 public:
  HullIndex(double mu, int generators) : mu_(mu), generators_(generators) {}

 protected:
  double mu() const { return mu_; }
  WrenchHull hull(const GraspGeometry& g) const {
    const WrenchFrame f = wrench_frame(g);
    return wrench_hull(primitive_wrenches(g, f, mu_, generators_));
  }
  static std::string flat_reason(const WrenchHull& h) {
    return "the primitive wrenches span " + dims_text(h.rank, h.dims) + " (no force closure)";
  }

 private:
  double mu_;
  int generators_;
};

class ForceClosure final : public HullIndex {
 public:
  using HullIndex::HullIndex;
  std::string name() const override { return "force_closure"; }
  // A ball of radius epsilon in the hull reaches no farther along a pure force direction than
  // the longest force of a primitive wrench.
  double upper_bound() const override { return std::sqrt(1.0 + mu() * mu()); }

 private:
  IndexValue DoEval(const GraspGeometry& g) const override {
    const WrenchHull h = hull(g);
    if (h.rank < h.dims) return {0.0, flat_reason(h)};
    if (!h.origin_inside) return {0.0, "the origin is not inside the hull of the primitive wrenches (no force closure)"};
    return {h.epsilon, ""};
  }
};

class GraspVolume final : public HullIndex {
 public:
  using HullIndex::HullIndex;
  std::string name() const override { return "grasp_volume"; }
  double upper_bound() const override { return std::numeric_limits<double>::infinity(); }

 private:
  IndexValue DoEval(const GraspGeometry& g) const override {
    const WrenchHull h = hull(g);
    if (h.rank < h.dims) return {0.0, flat_reason(h)};
    return {h.volume, ""};
  }
};

class Isotropy final : public QualityIndex {
 public:
  std::string name() const override { return "isotropy"; }
  double upper_bound() const override { return 1.0; }

 private:
  IndexValue DoEval(const GraspGeometry& g) const override {
    const WrenchFrame f = wrench_frame(g);
    const Eigen::MatrixXd G = grasp_matrix(g, f);
    if (G.cols() < f.dims) return {0.0, "the contact forces span " + dims_text(static_cast<int>(G.cols()), f.dims)};
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(G).singularValues();
    const int r = rank_of(s, s(0));
    if (r < f.dims) return {0.0, "the contact forces span " + dims_text(r, f.dims)};
    return {s(f.dims - 1) / s(0), ""};
  }
};

// The manipulability ellipsoid {nu : J qdot = G^T nu, |qdot| <= 1} of object twists nu (linear
// velocity of the reference, rho times the angular one), J the contact Jacobian: the pairs
// (qdot, nu) are the null space N of [J, -G^T]. Its axes are the singular values of
// N_nu (N_q^T N_q)^(-1/2) when N_q has full column rank (no twist without joint motion).
class Manipulability final : public QualityIndex {
 public:
  std::string name() const override { return "manipulability"; }
  double upper_bound() const override { return 1.0; }

 private:
  IndexValue DoEval(const GraspGeometry& g) const override {
    const WrenchFrame f = wrench_frame(g);
    const Eigen::MatrixXd J = contact_jacobian(g, f);
    const Eigen::MatrixXd Gt = grasp_matrix(g, f).transpose();
    const Eigen::Index m = J.cols(), d = f.dims;
    Eigen::MatrixXd A(J.rows(), m + d);
    A << J, -Gt;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd& s = svd.singularValues();
    const int rank = rank_of(s, s.size() ? s(0) : 0.0);
    const Eigen::Index nullity = A.cols() - rank;
    if (nullity == 0) return {0.0, "the hand cannot move the object in any direction"};
    const Eigen::MatrixXd N = svd.matrixV().rightCols(nullity);
    const Eigen::MatrixXd Nq = N.topRows(m), Nnu = N.bottomRows(d);
    const Eigen::JacobiSVD<Eigen::MatrixXd> q(Nq, Eigen::ComputeThinV);
    const Eigen::VectorXd& sq = q.singularValues();
    if (sq.size() < nullity || rank_of(sq, 1.0) < nullity)  // N has orthonormal columns: scale 1
      return {0.0, "the object can move with the joints still (the contacts do not hold it)"};
    // M's rank is N_nu's (V S^-1 is invertible); N_nu's entries are O(1), N being orthonormal.
    const int r = rank_of(Eigen::JacobiSVD<Eigen::MatrixXd>(Nnu).singularValues(), 1.0);
    if (r < d) return {0.0, "the hand moves the object in " + dims_text(r, static_cast<int>(d))};
    const Eigen::MatrixXd M = Nnu * q.matrixV() * sq.cwiseInverse().asDiagonal();
    const Eigen::VectorXd sm = Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues();
    return {sm(d - 1) / sm(0), ""};
  }
};

}  // namespace

IndexValue QualityIndex::Eval(const GraspGeometry& g) const {
  g.check();
  IndexValue v = DoEval(g);
  if (!(v.value >= 0.0 && v.value <= upper_bound()))
    throw std::logic_error(name() + " gave " + std::to_string(v.value) + ", outside its range");
  return v;
}

const std::vector<std::string>& quality_index_names() {
  static const std::vector<std::string> names = {"force_closure", "manipulability", "isotropy", "grasp_volume"};
  return names;
}

std::unique_ptr<QualityIndex> make_quality_index(const std::string& name, const std::map<std::string, double>& parameters) {
  const bool friction = name == "force_closure" || name == "grasp_volume";
  for (const auto& [key, value] : parameters)
    if (!friction || (key != "mu" && key != "cone_generators")) throw std::invalid_argument(name + " has no parameter '" + key + "'");
  if (friction && !(parameters.count("mu") && parameters.count("cone_generators")))
    throw std::invalid_argument(name + " needs mu and cone_generators");
  const double mu = friction ? parameters.at("mu") : 0.0;
  const double gens = friction ? parameters.at("cone_generators") : 0.0;
  if (friction && !(mu > 0.0)) throw std::invalid_argument("the friction coefficient mu must be positive");
  if (friction && !(gens >= 2 && gens == std::floor(gens) && gens <= 1e6))
    throw std::invalid_argument("cone_generators must be a whole number of at least 2");
  if (name == "force_closure") return std::make_unique<ForceClosure>(mu, static_cast<int>(gens));
  if (name == "grasp_volume") return std::make_unique<GraspVolume>(mu, static_cast<int>(gens));
  if (name == "isotropy") return std::make_unique<Isotropy>();
  if (name == "manipulability") return std::make_unique<Manipulability>();
  throw std::invalid_argument("unknown quality index '" + name + "'");
}

}  // namespace taskgrasp::quality
