#include "hand_arm_sampling.h"

#include <algorithm>

namespace taskgrasp::planner {
namespace {

/// Radical inverse in base 2 (the Van der Corput sequence).
double van_der_corput(unsigned long i) {
  double r = 0.0, f = 0.5;
  while (i) {
    if (i & 1ul) r += f;
    i >>= 1;
    f *= 0.5;
  }
  return r;
}

}  // namespace

std::vector<double> hypercube_centres(int max_cubes_log2) {
  std::vector<double> D{0.0, 1.0};
  for (unsigned long i = 1; i < (1ul << max_cubes_log2); ++i) D.push_back(van_der_corput(i));
  return D;
}

std::vector<double> iteration_centres(const std::vector<double>& centres, double di, double df) {
  std::vector<double> pass;
  const std::size_t wanted = centres.size();
  for (std::size_t q = 0; q < 64 * wanted && pass.size() < wanted; ++q) {
    const double d = centres[q % centres.size()];
    if (d >= di - 1e-12 && d <= df + 1e-12) pass.push_back(d);
  }
  return pass;
}

SphereFrame sphere_frame(const PalmIk& palm, const ApproachProblem& problem, const Eigen::VectorXd& xf) {
  SphereFrame s;
  const Eigen::Isometry3d palm_f = palm.palm_world(xf);
  s.reference = palm_f.linear();
  s.interest = problem.interest_point_world ? *problem.interest_point_world
                                            : Eigen::Vector3d(palm_f.translation() + 100.0 * palm_f.linear().col(0));
  return s;
}

std::optional<Eigen::VectorXd> sample_arm(const Eigen::VectorXd& base, double rho_b, double rho_x, double rho_alpha, bool linear,
                                          const PalmIk& palm, const SphereFrame& sphere, std::mt19937_64& rng, PlanStats& st) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  st.arm_samples++;
  Eigen::VectorXd a(HandArmSpace::kArm);
  if (linear) {
    for (int i = 0; i < HandArmSpace::kArm; ++i) a(i) = std::clamp(base(i) + rho_b * unit(rng), 0.0, 1.0);
  } else {
    const Eigen::Isometry3d palm_d = palm.palm_world(base);
    Eigen::Vector3d o = palm_d.translation();
    for (int i = 0; i < 3; ++i) o(i) += rho_x * unit(rng);
    const double alpha = wrist_constraint_alpha(palm_d, sphere.interest, sphere.reference) + rho_alpha * unit(rng);
    const auto sol = palm.nearest_ik(wrist_constraint_frame(o, alpha, sphere.interest, sphere.reference), base);
    if (!sol) {
      st.ik_failures++;
      return std::nullopt;
    }
    a = *sol;
  }
  return a;
}

std::optional<Eigen::VectorXd> sample_hand(const Eigen::VectorXd& arm, const Eigen::VectorXd& centre, const HandArmSpace& space,
                                           const MotionDirections* pmds, const PlannerParameters& p, std::mt19937_64& rng,
                                           PlanStats& st, int* pmds_used) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> box(0.0, 1.0);
  Eigen::VectorXd u(space.dims());
  u.head(HandArmSpace::kArm) = arm;
  const int nh = space.dims() - HandArmSpace::kArm;
  if (!p.use_pmds) {
    for (int i = 0; i < p.n_h; ++i) {
      for (int k = 0; k < nh; ++k) u(HandArmSpace::kArm + k) = box(rng);
      st.samples++;
      if (space.hand_valid(u)) {
        *pmds_used = nh;
        return u;
      }
    }
    return std::nullopt;
  }
  const int extra = pmds->has_thumb_direction() ? 1 : 0;
  const int last = std::min(p.max_pmds, pmds->pmd_count());
  if (p.hand_box_on_segment && p.segment_posture_first) {
    // eps = 0 first: the hand on the task motion direction, the arm's deviation alone.
    Eigen::VectorXd cand = centre;
    cand.head(HandArmSpace::kArm) = arm;
    st.samples++;
    if (space.hand_valid(cand)) {
      *pmds_used = 0;
      return cand;
    }
  }
  // Joint values (rad) of the candidates; the arm's part is replaced by `arm` below.
  Eigen::VectorXd q = space.to_rad(centre);
  const Eigen::VectorXd seg = q.tail(nh);  // B_h's centre with hand_box_on_segment
  for (int e = std::min(p.pmds, last); e <= last; ++e) {
    for (int i = 0; i < p.n_h; ++i) {
      Eigen::VectorXd eps(e + extra);
      for (int k = 0; k < e + extra; ++k) eps(k) = pmds->lambda_rad(k) * unit(rng);
      if (p.hand_box_on_segment) {
        // B_h centred on the task motion direction's point (thesis ref. [114]), not the mean.
        q.tail(nh) = pmds->map(eps) - pmds->mean_rad + seg;
      } else {
        q.tail(nh) = pmds->map(eps);
      }
      for (int k = HandArmSpace::kArm; k < space.dims(); ++k) q(k) = std::clamp(q(k), space.lo(k), space.hi(k));
      Eigen::VectorXd cand = space.from_rad(q);
      cand.head(HandArmSpace::kArm) = arm;
      st.samples++;
      if (space.hand_valid(cand)) {
        *pmds_used = e;
        return cand;
      }
    }
  }
  return std::nullopt;
}

}  // namespace taskgrasp::planner
