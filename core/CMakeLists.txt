# seabem::core — what every module shares: error types, the version, and the one home of each
# piece of shared physics and numerics (dispersion relation and encounter frequency, DOF names,
# Gauss-Legendre rules, CSV reading). Depends on nothing but the C++ library.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/seabem/version.hpp @ONLY)
add_library(seabem_core STATIC
  src/waves.cpp
  src/dofs.cpp
  src/gauss_legendre.cpp
  src/csv.cpp
)
target_include_directories(seabem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_library(seabem::core ALIAS seabem_core)
