# seabem::solver — influence matrices, linear solvers, radiation/diffraction, forces, RAOs.
add_library(seabem_solver STATIC
  src/linear_solver.cpp
  src/solver.cpp
  src/geometry.cpp
  src/assembly.cpp
  src/problems.cpp
  src/forces.cpp
  src/encounter.cpp
  src/symmetry.cpp
  src/lid.cpp
  src/motion.cpp
  src/richardson.cpp
  src/hmatrix.cpp
  src/iterative.cpp
  src/compressed.cpp
)
target_include_directories(seabem_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seabem_solver PUBLIC seabem_green seabem_mesh
                      PRIVATE OpenMP::OpenMP_CXX LAPACK::LAPACK BLAS::BLAS umfpack)
add_library(seabem::solver ALIAS seabem_solver)
