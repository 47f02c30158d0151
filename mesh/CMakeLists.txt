# seabem::mesh — panels as arrays, readers/writers, waterline split (CGAL), quality, hydrostatics.
# Two object groups so that I/O and geometry can be built and tested on their own.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)

add_library(seabem_mesh_core STATIC
  src/mesh.cpp
)
target_include_directories(seabem_mesh_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_mesh_core PUBLIC seabem::core Eigen3::Eigen fmt::fmt)

# Readers and writers (GDF, NEMOH .dat, HAMS .pnl, VTK, assimp formats).
add_library(seabem_mesh_io STATIC
  src/io.cpp
  src/io_gdf.cpp
  src/io_nemoh.cpp
  src/io_hams.cpp
  src/io_vtk.cpp
  src/io_off.cpp
  src/io_assimp.cpp
)
target_link_libraries(seabem_mesh_io PUBLIC seabem_mesh_core PRIVATE assimp::assimp)

# Waterline split (CGAL), connectivity, quality report, hydrostatics, generators.
add_library(seabem_mesh_geometry STATIC
  src/split.cpp
  src/intersect.cpp
  src/quality.cpp
  src/hydrostatics.cpp
  src/generate.cpp
  src/repair.cpp
  src/remesh.cpp
  src/cgal_surface.cpp
  src/sections.cpp
)
target_link_libraries(seabem_mesh_geometry PUBLIC seabem_mesh_core PRIVATE CGAL::CGAL)

add_library(seabem_mesh INTERFACE)
target_link_libraries(seabem_mesh INTERFACE seabem_mesh_core seabem_mesh_io seabem_mesh_geometry)
add_library(seabem::mesh ALIAS seabem_mesh)
