# seabem::spectra — wave spectra, encounter transform, response statistics (docs/spectra.md).
# Plain arrays / Eigen in, records out: no dependency on the solver or loads targets; only on
# seabem::core (error types, dispersion relation, quadrature).
add_library(seabem_spectra STATIC
  src/spectra.cpp
  src/encounter.cpp
  src/response.cpp
  src/linearisation.cpp
)
target_include_directories(seabem_spectra PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_spectra PUBLIC seabem::core Eigen3::Eigen)
add_library(seabem::spectra ALIAS seabem_spectra)
