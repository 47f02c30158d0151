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
  src/distributed.cpp
  src/hierarchical_lu.cpp
  src/stf.cpp
)
target_include_directories(seabem_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# One frequency over MPI ranks (distributed.cpp): PETSc with complex scalars (its GMRES and MUMPS)
# and OpenMPI. Debian's libpetsc-complex-dev keeps its pkg-config file under its own prefix.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
set(SEABEM_PETSC_DIR "/usr/lib/petscdir/petsc-complex" CACHE PATH "PETSc built with complex scalars")
set(ENV{PKG_CONFIG_PATH} "${SEABEM_PETSC_DIR}/lib/pkgconfig:$ENV{PKG_CONFIG_PATH}")
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
# For seabem.pc (cmake/install.cmake): what a static link of the solver needs.
set(SEABEM_SOLVER_LINK ${PETSC_LINK_LIBRARIES} ${MPI_CXX_LIBRARIES} CACHE INTERNAL "")
# The H-LU (hierarchical_lu.cpp): hmat-oss (Debian libhmat-oss-dev).
find_package(HMAT CONFIG REQUIRED)
target_link_libraries(seabem_solver PUBLIC seabem_green seabem_mesh
                      PRIVATE OpenMP::OpenMP_CXX LAPACK::LAPACK BLAS::BLAS umfpack MPI::MPI_CXX PkgConfig::PETSC HMAT::hmat)
add_library(seabem::solver ALIAS seabem_solver)
