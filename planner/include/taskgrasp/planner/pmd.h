// Principal motion directions of a hand (thesis §6.1): PCA of free-motion postures, with the
// thumb base kept as a separate direction, and the sampling box B_h of §7.1 (Eq. 7.1:
// x_h = E^T eps + mean, eps_i in [-lambda_i, lambda_i]).
//
// Posture sets are CSV files: optional '#' comment lines, a header naming one hand angle per
// column (full angle names, docs/spec-language.md: "index.mcp.flexion", "thumb.base"), then
// one posture a row in DEGREES. Columns of coupled followers (the SA hand's distal joints) are
// accepted and ignored (followers are recomputed from their leaders); every independent angle
// of the hand must have a column. Errors are grammar::SpecError at file:line:col.
#pragma once

#include "taskgrasp/grammar/spec.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace taskgrasp::planner {


struct PostureSet {
  std::vector<std::string> joints;  ///< independent angles of the hand, column order of `rad`
  Eigen::MatrixXd rad;              ///< one posture a row, radians
  std::string source;               ///< file name (or "memory")
};

/// Reads a posture CSV for `hand`. Throws grammar::SpecError with the file, line and column of
/// the offending cell (bad number, wrong cell count, unknown or duplicate column, a value
/// outside the joint's limits by more than 1e-6 deg) or of the header (missing column).
PostureSet read_postures_csv(const std::string& path, const grammar::HandSpec& hand);
/// The same from text; `name` is used in error locations.
PostureSet parse_postures_csv(const std::string& text, const std::string& name, const grammar::HandSpec& hand);

struct PmdOptions {
  std::string thumb_base = "thumb.base";  ///< kept out of the PCA, direction 0; "" for none
  /// lambda_i = lambda_sigmas * (standard deviation of the data along direction i).
  double lambda_sigmas = 2.0;
};

/// A base of the hand's subspace E: column 0 the thumb base's unit vector (if any), then the
/// PMDs by decreasing variance. Directions live in the coordinates `joints` (radians).
struct MotionDirections {
  std::vector<std::string> joints;
  Eigen::VectorXd mean_rad;       ///< x̄_h
  Eigen::MatrixXd directions;     ///< joints.size() x count(), orthonormal columns
  Eigen::VectorXd lambda_rad;     ///< half-widths of B_h, one per column
  Eigen::VectorXd variance;       ///< variance of the data along each column (rad^2)
  Eigen::VectorXd explained;      ///< PMD columns: cumulative fraction of the PCA variance (0 for the thumb base)
  int thumb_base_index = -1;      ///< index of the thumb base in `joints`, -1 if none
  bool has_thumb_direction() const { return thumb_base_index >= 0; }
  int count() const { return static_cast<int>(directions.cols()); }
  /// Number of PMD columns (excluding the thumb base).
  int pmd_count() const { return count() - (has_thumb_direction() ? 1 : 0); }
  /// MAP(eps) of Eq. 7.1: mean + directions.leftCols(eps.size()) * eps.
  Eigen::VectorXd map(const Eigen::VectorXd& eps) const;
};

/// PCA of the postures (covariance eigen-decomposition of the centred data of every joint but
/// the thumb base). Each PMD's sign is fixed so that its largest component is positive, so the
/// result is deterministic. Throws std::invalid_argument with fewer than 2 postures.
MotionDirections principal_motion_directions(const PostureSet& postures, const PmdOptions& options = {});

}  // namespace taskgrasp::planner
