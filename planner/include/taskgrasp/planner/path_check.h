// Independent re-check of a hand-arm path: its own interpolation (linear between consecutive
// waypoints in joint space, finer than any planner's), the FCL model's in_collision at every
// interpolated configuration, the joint limits of every waypoint, and the endpoints against
// the requested start and goal. Shares no code with the planners' motion validators.
//
// The interpolated configurations are checked by up to `threads` threads, in blocks taken in
// path order; the answer is the first configuration in collision in path order, whatever the
// threads' timing, so it is the same for any thread count.
#pragma once

#include "taskgrasp/planner/arm_model.h"
#include "taskgrasp/planner/collision_model.h"
#include "taskgrasp/planner/configuration.h"

#include <string>
#include <vector>

namespace taskgrasp::planner {

struct PathCheckOptions {
  double arm_step_rad = 0.0025;
  double hand_step_rad = 0.005;
  double endpoint_tolerance_rad = 1e-9;
  double limit_tolerance_rad = 1e-9;
  int threads = 2;  ///< 1: this thread only; 0: std::thread::hardware_concurrency()
};

struct PathCheck {
  bool ok = false;
  std::string problem;      ///< first problem found
  long configurations = 0;  ///< configurations checked for collision (up to the first that collides)
  int failing_segment = -1; ///< index of the first segment in collision (from waypoint i to i+1)
};

PathCheck check_path(const ArmModel& arm, const grammar::HandSpec& hand, const CollisionModel& model,
                     const std::vector<Configuration>& path, const Configuration& start, const Configuration& goal,
                     const PathCheckOptions& options = {});

}  // namespace taskgrasp::planner
