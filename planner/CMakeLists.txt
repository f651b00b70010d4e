# taskgrasp::planner — approach planning for the hand on a 6R arm (thesis ch.6-7): arm
# kinematics (URDF, closed-form IK), the hand-arm collision model (FCL), scenes.
find_package(fcl 0.7 REQUIRED)

add_library(taskgrasp_planner
  src/arm_ik.cpp
  src/arm_model.cpp
  src/collision_geometry.cpp
  src/collision_model.cpp
)
add_library(taskgrasp::planner ALIAS taskgrasp_planner)
target_include_directories(taskgrasp_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_planner
  PUBLIC taskgrasp::compiler taskgrasp::grammar
  PRIVATE taskgrasp::urdf taskgrasp::mesh fcl taskgrasp_warnings)
