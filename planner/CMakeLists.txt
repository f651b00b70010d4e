# taskgrasp::planner — approach planning for the hand on a 6R arm (thesis ch.6-7): arm
# kinematics (URDF, closed-form IK), the hand-arm collision model (FCL), scenes, principal
# motion directions (PCA of posture CSVs), the planner of Algorithm 7.4 and the OMPL PRM /
# RRTConnect baselines (OMPL), and approach tasks from the grammar's plan block.
find_package(fcl 0.7 REQUIRED)
find_package(Threads REQUIRED)
find_package(ompl REQUIRED)  # Debian's libompl-dev: /usr/share/ompl/cmake/omplConfig.cmake

add_library(taskgrasp_planner
  src/arm_ik.cpp
  src/arm_model.cpp
  src/collision_geometry.cpp
  src/collision_model.cpp
  src/approach_planner.cpp
  src/approach_task.cpp
  src/baselines.cpp
  src/hand_arm_sampling.cpp
  src/hand_arm_space.cpp
  src/lift.cpp
  src/palm_ik.cpp
  src/path_check.cpp
  src/path_finder.cpp
  src/pmd.cpp
  src/portfolio.cpp
  src/race.cpp
  src/roadmap.cpp
  src/bounding_volumes.cpp
)
add_library(taskgrasp::planner ALIAS taskgrasp_planner)
target_include_directories(taskgrasp_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_planner
  PUBLIC taskgrasp::compiler taskgrasp::grammar
  PRIVATE taskgrasp::urdf taskgrasp::mesh fcl ${OMPL_LIBRARIES} Threads::Threads taskgrasp_warnings)
target_include_directories(taskgrasp_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# For run manifests (runtime/src/pipeline.cpp): the versions this planner is built against.
target_compile_definitions(taskgrasp_planner INTERFACE TASKGRASP_OMPL_VERSION="${OMPL_VERSION}" TASKGRASP_FCL_VERSION="${fcl_VERSION}")
