# Test suite. Unit tests are GoogleTest executables registered per test case with CTest.
include(GoogleTest)

add_library(taskgrasp_test_support STATIC compiler/test_support.cpp)
target_include_directories(taskgrasp_test_support PUBLIC compiler)
target_link_libraries(taskgrasp_test_support PUBLIC taskgrasp::compiler)
target_compile_definitions(taskgrasp_test_support PUBLIC TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(compiler_tests
  compiler/compile_test.cpp
  compiler/kinematic_tree_test.cpp
  compiler/golden_test.cpp
  compiler/ir_diff_test.cpp
)
target_link_libraries(compiler_tests PRIVATE taskgrasp_test_support taskgrasp::runtime yaml-cpp GTest::gtest_main taskgrasp_warnings)  # yaml-cpp: reads planner.yaml back
gtest_discover_tests(compiler_tests DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/grammar/CMakeLists.txt)
  add_subdirectory(grammar)
endif()
if(TASKGRASP_PLANNER)
  add_subdirectory(planner)
endif()

add_executable(urdf_import_test compiler/urdf_import_test.cpp)
target_include_directories(urdf_import_test SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})  # also calls urdfdom directly
target_link_libraries(urdf_import_test PRIVATE taskgrasp::urdf ${urdfdom_LIBRARIES} GTest::gtest_main taskgrasp_warnings)
target_compile_definitions(urdf_import_test PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(urdf_import_test DISCOVERY_TIMEOUT 60)

add_executable(runtime_tests runtime/grasp_artefact_test.cpp runtime/grasp_quality_test.cpp runtime/json_text_test.cpp runtime/pipeline_test.cpp runtime/run_directory_test.cpp runtime/solve_test.cpp)
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)  # json_text.h, internal
target_link_libraries(runtime_tests PRIVATE taskgrasp_test_support taskgrasp::runtime taskgrasp::solver nlohmann_json::nlohmann_json GTest::gtest_main taskgrasp_warnings)
if(TASKGRASP_SANITIZE)
  target_compile_definitions(runtime_tests PRIVATE TASKGRASP_SANITIZED=1)
endif()
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)

add_executable(solver_tests
  solver/branch_and_prune_test.cpp
  solver/certify_test.cpp
  solver/interval_test.cpp
  solver/lp_contractor_test.cpp
  solver/newton_test.cpp
  solver/propagation_test.cpp
)
target_include_directories(solver_tests PRIVATE solver ${PROJECT_SOURCE_DIR}/solver/src)  # lp test checks internal polytopes
target_link_libraries(solver_tests PRIVATE taskgrasp_test_support taskgrasp::solver GTest::gtest_main taskgrasp_warnings)
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60)

add_executable(quality_tests quality/quality_index_test.cpp)
target_link_libraries(quality_tests PRIVATE taskgrasp::quality GTest::gtest_main taskgrasp_warnings)
gtest_discover_tests(quality_tests DISCOVERY_TIMEOUT 60)

add_executable(solver_timing solver/solver_timing.cpp)  # a measurement program, not a test
target_include_directories(solver_timing PRIVATE solver)
target_link_libraries(solver_timing PRIVATE taskgrasp_test_support taskgrasp::solver taskgrasp_warnings)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.solve COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.py $<TARGET_FILE:taskgrasp> ${PROJECT_SOURCE_DIR})
if(TASKGRASP_PLANNER)
  add_test(NAME cli.plan COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_test.py $<TARGET_FILE:taskgrasp> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan PROPERTIES LABELS planner)
endif()
