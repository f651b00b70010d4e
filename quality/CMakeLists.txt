# taskgrasp::quality — the grasp quality indices of thesis ch.4 (force closure, grasp volume,
# isotropy, manipulability) on a grasp's contact geometry, with qhull for wrench hulls.
find_package(Qhull REQUIRED)  # Debian: libqhull-dev (Qhull::qhull_r, the reentrant C library)

add_library(taskgrasp_quality
  src/grasp_geometry.cpp
  src/quality_index.cpp
  src/wrench_hull.cpp
)
add_library(taskgrasp::quality ALIAS taskgrasp_quality)
target_include_directories(taskgrasp_quality PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(taskgrasp_quality PUBLIC Eigen3::Eigen PRIVATE Qhull::qhull_r taskgrasp_warnings)
# For run manifests (runtime/src/pipeline.cpp): the qhull version the indices are computed with.
target_compile_definitions(taskgrasp_quality INTERFACE TASKGRASP_QHULL_VERSION="${Qhull_VERSION}")
