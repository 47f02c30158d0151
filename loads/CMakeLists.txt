# seabem::loads — pressures -> sectional loads at cuts, mass distributions (docs/loads.md).
add_library(seabem_loads STATIC
  src/loads.cpp
  src/mass.cpp
)
target_include_directories(seabem_loads PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_loads PUBLIC seabem_solver seabem_mesh)
add_library(seabem::loads ALIAS seabem_loads)
