// The grasp quality indices of thesis ch.4, each a QualityIndex evaluated on a GraspGeometry.
//
//  - force_closure: Ferrari and Canny's epsilon (L1) in the grasp's wrench frame
//    (grasp_geometry.h): the distance from the origin to the nearest facet of the hull of the
//    primitive wrenches, forces of unit normal component along `cone_generators` edges of each
//    contact's friction cone (coefficient `mu`): the largest wrench, in its worst direction,
//    that contact forces whose normal components sum to 1 resist. 0 without force closure; at
//    most sqrt(1 + mu^2); never smaller for a larger mu. Thesis Figs. 4.7 and 4.10.
//  - grasp_volume: the volume of that hull (in the same dimensionless wrench space), 0 unless
//    the wrenches span it.
//  - isotropy: the smallest singular value of the grasp matrix over its largest: how evenly
//    the contacts' forces reach every wrench direction. In [0, 1].
//  - manipulability: the inverse condition number of the grasp's manipulability ellipsoid (the
//    object twists that joint velocities of unit norm make, the contacts holding), the ratio of
//    its shortest axis to its longest (thesis Fig. 4.8). 0 when the hand cannot move the
//    object in some direction, or the object can move with the joints still. In [0, 1].
//
// Each index comes with the reason for a 0 ("the primitive wrenches span 5 of 6 dimensions"),
// so that a report says why, not only what. Eval checks the geometry and that the value is in
// the index's range; each index computes it in DoEval.
#pragma once

#include "taskgrasp/quality/grasp_geometry.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace taskgrasp::quality {

struct IndexValue {
  double value = 0.0;
  std::string reason;  ///< why the value is 0 (empty otherwise)
};

class QualityIndex {
 public:
  virtual ~QualityIndex() = default;
  virtual std::string name() const = 0;
  /// The largest value the index can take (infinity for grasp_volume); the least is 0.
  virtual double upper_bound() const = 0;
  /// The index at `g`: checks the geometry (GraspGeometry::check), evaluates, and throws
  /// std::logic_error if the value is outside [0, upper_bound()].
  IndexValue Eval(const GraspGeometry& g) const;

 private:
  virtual IndexValue DoEval(const GraspGeometry& g) const = 0;
};

/// The index names make_quality_index knows, in the spec language's order.
const std::vector<std::string>& quality_index_names();

/// The index `name` with its parameters (force_closure and grasp_volume: `mu` and
/// `cone_generators`, both required; the others none). Throws std::invalid_argument for an
/// unknown name, a parameter missing, or one the index does not take.
std::unique_ptr<QualityIndex> make_quality_index(const std::string& name, const std::map<std::string, double>& parameters);

}  // namespace taskgrasp::quality
