# Tests of taskgrasp::planner: arm kinematics (FK, closed-form IK), the hand-arm collision model,
# the shipped arm and scene specs, principal motion directions (pmd_test), and the approach
# planner, approach tasks and OMPL baselines (approach_planner_test; ~5 s). Wired in by
# tests/CMakeLists.txt; the benchmark is bench/plan_bench.cpp, not a test.
include(GoogleTest)

add_executable(planner_tests
  arm_ik_test.cpp
  arm_model_test.cpp
  collision_geometry_test.cpp
  collision_model_test.cpp
  scene_test.cpp
  pmd_test.cpp
  approach_planner_test.cpp
  bounding_volumes_test.cpp
)
target_link_libraries(planner_tests PRIVATE taskgrasp::planner taskgrasp::urdf GTest::gtest_main taskgrasp_warnings)
target_include_directories(planner_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)  # internal headers under test
target_compile_definitions(planner_tests PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(planner_tests TEST_PREFIX planner. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner)

