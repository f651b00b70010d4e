# Tests of taskgrasp::planner: arm kinematics (FK, closed-form IK), the hand-arm collision model
# and the shipped arm and scene specs. Wired in by tests/CMakeLists.txt.
include(GoogleTest)

add_executable(planner_tests
  arm_ik_test.cpp
  arm_model_test.cpp
  collision_geometry_test.cpp
  collision_model_test.cpp
  scene_test.cpp
)
target_link_libraries(planner_tests PRIVATE taskgrasp::planner taskgrasp::urdf GTest::gtest_main taskgrasp_warnings)
target_compile_definitions(planner_tests PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(planner_tests TEST_PREFIX planner. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner)
