# Tests of taskgrasp::planner: arm kinematics (FK, closed-form IK), the hand-arm collision model,
# the shipped arm and scene specs, principal motion directions (pmd_test), and the approach
# planner, approach tasks and OMPL baselines (approach_planner_test; ~5 s). Wired in by
# tests/CMakeLists.txt; the benchmark is bench/plan_bench.cpp, not a test (its statistics and
# thesis tables are tested here, and a smoke test runs it on two seeds).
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
  bench_statistics_test.cpp
  thesis_tables_test.cpp
)
target_link_libraries(planner_tests PRIVATE taskgrasp::planner taskgrasp::urdf GTest::gtest_main taskgrasp_warnings)
target_include_directories(planner_tests SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src ${PROJECT_SOURCE_DIR}/bench)  # internal headers under test
target_compile_definitions(planner_tests PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(planner_tests TEST_PREFIX planner. DISCOVERY_TIMEOUT 60 PROPERTIES LABELS planner)

# The plan benchmark still runs and prints its report: two seeds of the table task, the
# floors at the end (the straight motion's, its Manhattan form's, the returned paths').
if(TASKGRASP_BENCH)
  add_test(NAME planner.plan_bench_smoke
           COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 2 --planners pmd,rrtc --tasks can_on_table --markdown)
  set_tests_properties(planner.plan_bench_smoke PROPERTIES LABELS planner
                       PASS_REGULAR_EXPRESSION "\\| can_on_table \\| 16\\.83 s \\(classical 915\\.28 s\\), Table 7\\.2 \\| 100%.*ms, [0-9]+x; [0-9.]+ ms; [0-9.]+ ms, [0-9.]+x \\|")
  # --thesis: Table 7.2's rows, the planner with and without PMDs beside the thesis's.
  add_test(NAME planner.plan_bench_thesis
           COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 2 --planners pmd-1,nopmd-1 --tasks can_on_table --thesis)
  set_tests_properties(planner.plan_bench_thesis PROPERTIES LABELS planner
                       PASS_REGULAR_EXPRESSION "\\| Time to find a solution \\[s\\] \\| 16\\.83 \\| 915\\.28 \\| [0-9.]+ \\| [0-9.]+ \\|")
  # A range of its own for one RRTConnect column (NAME@R), and its misuse.
  add_test(NAME planner.plan_bench_range_column
           COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 1 --planners pmd-1,rrtc@0.05 --tasks can_on_table --markdown)
  set_tests_properties(planner.plan_bench_range_column PROPERTIES LABELS planner
                       PASS_REGULAR_EXPRESSION "\\| RRTC straight, range 0\\.05: success, t, t_sol \\|")
  add_test(NAME planner.plan_bench_range_misuse
           COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 1 --planners pmd-1@0.05 --tasks can_on_table)
  set_tests_properties(planner.plan_bench_range_misuse PROPERTIES LABELS planner
                       PASS_REGULAR_EXPRESSION "planner 'pmd-1@0\\.05': only RRTConnect takes a range")
  # A mistake in PLAN_BENCH_SET is reported before any run, not thrown out of one.
  add_test(NAME planner.plan_bench_set_misuse COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 1 --tasks can_on_table)
  set_tests_properties(planner.plan_bench_set_misuse PROPERTIES LABELS planner ENVIRONMENT "PLAN_BENCH_SET=lift_mm=3x"
                       PASS_REGULAR_EXPRESSION "^PLAN_BENCH_SET: 'lift_mm=3x': the value is not a number\n$")
  # A spec file given to --tasks: its errors name file:line:col.
  add_test(NAME planner.plan_bench_bad_task
           COMMAND $<TARGET_FILE:taskgrasp_plan_bench> --seeds 1 --tasks ${PROJECT_SOURCE_DIR}/tests/bad_input/box_negative.yaml)
  set_tests_properties(planner.plan_bench_bad_task PROPERTIES LABELS planner
                       PASS_REGULAR_EXPRESSION "box_negative\\.yaml:6:23: error: box edges must be positive")
endif()

