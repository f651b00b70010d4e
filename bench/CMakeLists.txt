add_executable(taskgrasp_bench compile_bench.cpp)
target_link_libraries(taskgrasp_bench PRIVATE taskgrasp::runtime benchmark::benchmark taskgrasp_warnings)
target_compile_definitions(taskgrasp_bench PRIVATE TASKGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
