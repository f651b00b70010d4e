add_executable(taskgrasp_bench compile_bench.cpp)
target_link_libraries(taskgrasp_bench PRIVATE taskgrasp::runtime benchmark::benchmark taskgrasp_warnings)
target_compile_definitions(taskgrasp_bench PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(taskgrasp_solve_bench solve_bench.cpp)
target_link_libraries(taskgrasp_solve_bench PRIVATE taskgrasp::runtime taskgrasp::solver taskgrasp_warnings)
target_compile_definitions(taskgrasp_solve_bench PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET taskgrasp::planner)
  add_executable(taskgrasp_plan_bench plan_bench.cpp)
  target_link_libraries(taskgrasp_plan_bench PRIVATE taskgrasp::planner taskgrasp::urdf taskgrasp_warnings)
  target_compile_definitions(taskgrasp_plan_bench PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(taskgrasp_collision_bench collision_bench.cpp)
  target_link_libraries(taskgrasp_collision_bench PRIVATE taskgrasp::planner taskgrasp::urdf benchmark::benchmark taskgrasp_warnings)
  target_compile_definitions(taskgrasp_collision_bench PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
