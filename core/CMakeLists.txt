# seabem::core — what every module shares: error types, the version, and the one home of each
# piece of shared physics and numerics (dispersion relation and encounter frequency, DOF names,
# Gauss-Legendre rules, CSV reading). Depends on nothing but the C++ library.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/seabem/version.hpp @ONLY)
set(SEABEM_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
add_custom_target(seabem_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUTPUT=${SEABEM_REVISION_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/revision.cmake
  BYPRODUCTS ${SEABEM_REVISION_CPP}
  COMMENT "The source's git revision")
add_library(seabem_core STATIC
  src/waves.cpp
  src/dofs.cpp
  src/gauss_legendre.cpp
  src/special.cpp
  src/csv.cpp
  ${SEABEM_REVISION_CPP}
)
add_dependencies(seabem_core seabem_revision)
target_include_directories(seabem_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(seabem::core ALIAS seabem_core)
