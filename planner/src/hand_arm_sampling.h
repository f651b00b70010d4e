// Internal to the planner library: how the Algorithm 7.4 planner (approach_planner.h) draws
// its samples — the hypercube centres along the arm segment x_i -> x_f in Van der Corput order
// (VANDERCORPUT), an arm configuration around a centre (SAMPLEARM, Alg. 7.1: LINEAR or
// SPHERE) and a hand posture for it along the principal motion directions (SAMPLEHAND,
// Alg. 7.2). Apart from the search loop, which decides where to sample and what to do with a
// sample, because these only draw: each takes the generator and draws from it in a fixed order.
#pragma once

#include "taskgrasp/planner/approach_planner.h"
#include "taskgrasp/planner/hand_arm_space.h"
#include "taskgrasp/planner/pmd.h"
#include "palm_ik.h"

#include <Eigen/Core>

#include <optional>
#include <random>
#include <vector>

namespace taskgrasp::planner {

/// VANDERCORPUT: the hypercube centres, a fixed grid of 2^max_cubes_log2 intervals (so that
/// d_i and d_f stay on it) in Van der Corput order: 0, 1, 1/2, 1/4, 3/4, ...
std::vector<double> hypercube_centres(int max_cubes_log2);

/// One iteration's centres: passes over `centres` (restricted to [d_i, d_f]) repeated until
/// there are as many as `centres` (in at most 64 passes), so that one iteration draws at least
/// that many samples whatever the width of [d_i, d_f].
std::vector<double> iteration_centres(const std::vector<double>& centres, double di, double df);

/// SPHERE's reference frame and point of interest P (Eqs. 6.1-6.4).
struct SphereFrame {
  Eigen::Matrix3d reference = Eigen::Matrix3d::Identity();
  Eigen::Vector3d interest = Eigen::Vector3d::Zero();
};

/// The reference is x_f's palm orientation; P is the problem's point of interest, by default
/// 100 mm in front of x_f's palm along its x axis.
SphereFrame sphere_frame(const PalmIk& palm, const ApproachProblem& problem, const Eigen::VectorXd& xf);

/// SAMPLEARM (Alg. 7.1) around `base` (normalised arm angles: the segment's point, or a node's
/// arm in an expansion): LINEAR (`linear`) within rho_b of it, or SPHERE, the palm moved within
/// rho_x and turned within rho_alpha about the line to P, and the IK solution nearest `base`
/// (none if there is none, counted in PlanStats::ik_failures).
std::optional<Eigen::VectorXd> sample_arm(const Eigen::VectorXd& base, double rho_b, double rho_x, double rho_alpha, bool linear,
                                          const PalmIk& palm, const SphereFrame& sphere, std::mt19937_64& rng, PlanStats& st);

/// SAMPLEHAND (Alg. 7.2) for `arm`, which must have passed arm_valid: the candidates are
/// checked with hand_valid only. `centre`: the full configuration whose hand posture centres
/// B_h (the segment's point, or a node's configuration in an expansion). *pmds_used receives
/// the PMDs of the box the posture came from (0: the centre's own posture; without PMDs, the
/// hand's coordinates).
std::optional<Eigen::VectorXd> sample_hand(const Eigen::VectorXd& arm, const Eigen::VectorXd& centre, const HandArmSpace& space,
                                           const MotionDirections* pmds, const PlannerParameters& p, std::mt19937_64& rng,
                                           PlanStats& st, int* pmds_used);

}  // namespace taskgrasp::planner
