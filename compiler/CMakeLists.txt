# taskgrasp::compiler — spec -> equation-system IR (thesis ch.3) and planner configuration.
add_library(taskgrasp_compiler
  src/artefact_path.cpp
  src/compile_task.cpp
  src/configuration.cpp
  src/ir_diff.cpp
  src/ir_text.cpp
  src/kinematic_tree.cpp
  src/kinematics.cpp
  src/planner_config.cpp
  src/polynomial.cpp
  src/system.cpp
  src/transforms.cpp
)
add_library(taskgrasp::compiler ALIAS taskgrasp_compiler)
target_include_directories(taskgrasp_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_compiler PUBLIC taskgrasp::grammar PRIVATE taskgrasp_warnings)

# URDF import: its own library, because it is the only user of urdfdom.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/urdf_import.cpp)
  add_library(taskgrasp_urdf src/urdf_import.cpp)
  add_library(taskgrasp::urdf ALIAS taskgrasp_urdf)
  target_include_directories(taskgrasp_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(taskgrasp_urdf SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(taskgrasp_urdf PUBLIC taskgrasp::grammar PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 taskgrasp_warnings)
endif()

# Mesh IO: its own library, because it is the only user of CGAL (slow to compile, -frounding-math).
add_library(taskgrasp_mesh src/mesh_io.cpp)
add_library(taskgrasp::mesh ALIAS taskgrasp_mesh)
target_include_directories(taskgrasp_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(taskgrasp_mesh PRIVATE -O1)  # CGAL costs ~1 GB per TU at -O3; this TU is IO only
target_link_libraries(taskgrasp_mesh PUBLIC taskgrasp::grammar PRIVATE CGAL::CGAL)
