cmake_minimum_required(VERSION 3.25)
project(taskgrasp VERSION 0.1.0 LANGUAGES CXX)

# taskgrasp: compiles grasp-task specs into polynomial equation systems (Rosales 2012, ch.3)
# and runs them through a staged solver pipeline. Layers: runtime -> compiler -> grammar.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TASKGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TASKGRASP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TASKGRASP_BENCH "Build the benchmarks" ON)
option(TASKGRASP_PLANNER "Build the plan stage (OMPL, FCL)" ON)

add_library(taskgrasp_warnings INTERFACE)
target_compile_options(taskgrasp_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(TASKGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen picks its own aligned allocator under ASan (__SANITIZE_ADDRESS__), while OMPL's
  # un-instrumented inline Eigen code frees with plain free(): the two mix in one process
  # (ASan: "free on address which was not malloc()-ed" in ompl::base::ProjectionMatrix).
  # glibc's malloc is 16-byte aligned on x86-64, which is all Eigen needs here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)  # the XML of a URDF checked first, for the line of a syntax error
if(NOT urdfdom_VERSION)  # Debian's urdfdom-config.cmake sets none; its pkg-config file does
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(URDFDOM_PC QUIET urdfdom)
  set(urdfdom_VERSION "${URDFDOM_PC_VERSION}")
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)  # only mesh IO uses CGAL
find_package(CGAL REQUIRED)
find_package(GTest REQUIRED)

add_compile_definitions(TASKGRASP_VERSION="${PROJECT_VERSION}")

add_subdirectory(grammar)
add_subdirectory(compiler)
add_subdirectory(solver)
add_subdirectory(quality)
if(TASKGRASP_PLANNER)
  add_subdirectory(planner)
endif()
add_subdirectory(runtime)

enable_testing()
add_subdirectory(tests)
if(TASKGRASP_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(TASKGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()
