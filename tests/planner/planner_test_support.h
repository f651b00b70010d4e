// Shared helpers for the planner tests: loading the shipped arm, hand, object and scene specs.
#pragma once

#include "taskgrasp/compiler/urdf_import.h"
#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/planner/arm_model.h"

#include <Eigen/Geometry>

#include <string>
#include <variant>

#ifndef TASKGRASP_SOURCE_DIR
#error "TASKGRASP_SOURCE_DIR must name the repository root"
#endif

namespace taskgrasp::planner::testing {

inline std::string source_path(const std::string& rel) { return std::string(TASKGRASP_SOURCE_DIR) + "/" + rel; }

template <typename T>
T load(const std::string& rel) {
  grammar::LoadOptions options;
  options.urdf_importer = compiler::import_urdf_hand;
  return std::get<T>(grammar::load_spec_file(source_path(rel), options).spec);
}

inline const ArmModel& tx90() {
  static const ArmModel arm = ArmModel::from_spec(load<grammar::ArmSpec>("specs/arms/tx90.yaml"));
  return arm;
}

inline const grammar::HandSpec& sah() {
  static const grammar::HandSpec hand = load<grammar::HandSpec>("specs/hands/sah.yaml");
  return hand;
}

inline double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

/// Largest difference of translation (mm) and rotation entries between two poses.
inline double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double* rotation_error = nullptr) {
  if (rotation_error) *rotation_error = (a.linear() - b.linear()).cwiseAbs().maxCoeff();
  return (a.translation() - b.translation()).cwiseAbs().maxCoeff();
}

}  // namespace taskgrasp::planner::testing
