// From a point of an equation system back to a hand-object configuration.
//
// The solver finds values of all system variables; what a user (and the independent check)
// needs is the configuration: joint angles, the object's pose and the contact parameters.
// Angles are recovered from the relative rotation of each joint's two links; fingers that are
// not in the system keep the angle in their limits nearest to zero.
#pragma once

#include "taskgrasp/compiler/compile_task.h"
#include "taskgrasp/compiler/system.h"
#include "taskgrasp/grammar/spec.h"

#include <vector>

namespace taskgrasp::compiler {

Configuration configuration_from_point(const grammar::TaskSpec& task, const System& original, const std::vector<double>& x);

/// Angle of a revolute joint (or the two of a universal joint) from the rotations of its links.
std::vector<double> joint_angles(const grammar::JointSpec& joint, const Eigen::Matrix3d& parent, const Eigen::Matrix3d& child);

}  // namespace taskgrasp::compiler
