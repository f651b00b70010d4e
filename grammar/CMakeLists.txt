# taskgrasp::grammar — the task-spec language: YAML -> validated spec values.
find_package(OpenSSL REQUIRED)
add_library(taskgrasp_grammar
  src/bezier.cpp
  src/diagnostics.cpp
  src/document_store.cpp
  src/expression.cpp
  src/file_digest.cpp
  src/geometry_reader.cpp
  src/hand_reader.cpp
  src/loader.cpp
  src/object_arm_scene_readers.cpp
  src/reader.cpp
  src/reference.cpp
  src/task_reader.cpp
  src/value.cpp
)
add_library(taskgrasp::grammar ALIAS taskgrasp_grammar)
target_include_directories(taskgrasp_grammar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_grammar
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp OpenSSL::Crypto taskgrasp_warnings)
