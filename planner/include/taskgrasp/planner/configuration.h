// A hand-arm configuration x = (x_a, x_h) of thesis ch.7 (X = X_h x X_a): the six arm joint
// angles and the hand's joint angles by full angle name ("index.mcp.flexion", "thumb.base").
// Missing hand angles are 0; coupled followers are recomputed from their leaders by the models
// that use a configuration, whatever value they are given.
#pragma once

#include "taskgrasp/planner/arm_model.h"

#include <map>
#include <string>

namespace taskgrasp::planner {

struct Configuration {
  ArmAngles arm_rad{};
  std::map<std::string, double> hand_rad;
};

}  // namespace taskgrasp::planner
