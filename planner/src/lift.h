// Internal to the planner library: the lift nodes of the Algorithm 7.4 planner
// (PlannerParameters::lift_mm, beyond the thesis; approach_planner.h) — the retreat and
// approach along the vertical of pick-and-place planners, added to the roadmap before the first
// sample. Apart from the search loop because it is a complete construction of its own: it reads
// only x_i, x_f and the parameters, and adds a chain of nodes and edges or nothing.
#pragma once

#include "taskgrasp/planner/approach_planner.h"
#include "taskgrasp/planner/hand_arm_space.h"
#include "palm_ik.h"
#include "roadmap.h"

#include <Eigen/Core>

namespace taskgrasp::planner {

/// The lift nodes of PlannerParameters::lift_mm: x_i and x_f raised in lift_step_mm steps,
/// and at each height a transfer between them: the hand opened (flexions at their lower
/// limits, x_f's thumb base), the arm moved, the hand closed to x_f's. Each raised
/// configuration is checked as a sample is (the open-hand ones, whose arm is a raised
/// one's, by their hand's pairs); every motion is
/// tested as CONNECTSAMPLE tests an edge (lazy_edge_points); the nodes join the roadmap only when
/// the transfer is found, so that a scene where it fails keeps the roadmap it would have had.
/// Only for a caged goal: one whose palm, carried lift_cage_mm back along its -x with x_f's
/// hand, collides (or the motion there, tested coarsely); every goal is when lift_cage_mm is 0.
/// `roadmap` holds x_i as node 0 and x_f as node 1; st.lift_mm receives the transfer's height.
void add_lift_nodes(Roadmap& roadmap, const Eigen::VectorXd& xi, const Eigen::VectorXd& xf, const HandArmSpace& space,
                    const PalmIk& palm, const PlannerParameters& p, PlanStats& st);

}  // namespace taskgrasp::planner
