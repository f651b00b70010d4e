# taskgrasp::runtime — stages, run directories, artefacts; and the thin `taskgrasp` CLI.
add_library(taskgrasp_runtime
  src/compile_stage.cpp
  src/compiled_task.cpp
  src/grasp_artefact.cpp
  src/grasp_quality.cpp
  src/json_text.cpp
  src/pipeline.cpp
  src/quality_stage.cpp
  src/run_directory.cpp
  src/solve_stage.cpp
)
add_library(taskgrasp::runtime ALIAS taskgrasp_runtime)
target_include_directories(taskgrasp_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_runtime
  PUBLIC taskgrasp::compiler taskgrasp::solver taskgrasp::quality
  PRIVATE taskgrasp::urdf taskgrasp::mesh nlohmann_json::nlohmann_json taskgrasp_warnings)
target_compile_definitions(taskgrasp_runtime PRIVATE
  TASKGRASP_YAMLCPP_VERSION="${yaml-cpp_VERSION}" TASKGRASP_URDFDOM_VERSION="${urdfdom_VERSION}")
if(TARGET taskgrasp::planner)  # the plan stage (thesis ch.7), with OMPL and FCL
  target_sources(taskgrasp_runtime PRIVATE src/plan_stage.cpp src/grasp_interference.cpp src/grasp_reach.cpp)
  target_link_libraries(taskgrasp_runtime PRIVATE taskgrasp::planner)
  target_compile_definitions(taskgrasp_runtime PUBLIC TASKGRASP_HAS_PLANNER=1)
else()
  target_sources(taskgrasp_runtime PRIVATE src/without_planner.cpp)
endif()

add_executable(taskgrasp cli/main.cpp)
target_link_libraries(taskgrasp PRIVATE taskgrasp::runtime CLI11::CLI11 taskgrasp_warnings)
if(TARGET taskgrasp::planner)  # the CLI sets OMPL's process-wide log level, once
  target_link_libraries(taskgrasp PRIVATE taskgrasp::planner)
endif()
