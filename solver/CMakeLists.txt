# taskgrasp::solver — the solve stage's machinery (thesis §3.3): boxes, contractors (interval
# propagation), Newton on the original system, Krawczyk certification, and the branch-and-prune
# search that composes them, and LP box shrinking over polytope relaxations with COIN-OR CLP.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)  # COIN-OR CLP (Debian: coinor-libclp-dev)

add_library(taskgrasp_solver
  src/branch_and_prune.cpp
  src/certify.cpp
  src/evaluator.cpp
  src/grasp_solver.cpp
  src/interval.cpp
  src/lp_contractor.cpp
  src/newton.cpp
  src/polytope.cpp
  src/posture_search.cpp
  src/propagation.cpp
)
add_library(taskgrasp::solver ALIAS taskgrasp_solver)
target_include_directories(taskgrasp_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(taskgrasp_solver PUBLIC taskgrasp::compiler Eigen3::Eigen PRIVATE PkgConfig::CLP taskgrasp_warnings)
# For run manifests (runtime/src/pipeline.cpp): the CLP version this solver is built against.
target_compile_definitions(taskgrasp_solver INTERFACE TASKGRASP_CLP_VERSION="${CLP_VERSION}")
# Outward rounding assumes one rounding per written operation: no FMA contraction.
target_compile_options(taskgrasp_solver PRIVATE -ffp-contract=off)
find_package(Threads REQUIRED)
target_link_libraries(taskgrasp_solver PUBLIC Threads::Threads)
