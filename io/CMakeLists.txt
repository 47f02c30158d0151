# SPDX-License-Identifier: GPL-3.0-or-later
# seabem::io — the files of a run: atomic writes, CSV tables with their '#' header block, the
# hydrodynamic database record and its WAMIT, NetCDF and VTK writers, the --resume cache, and the
# readers of a run folder (`seabem report OUTD`). Knows nothing about decks.
find_package(netCDF REQUIRED)
add_library(seabem_io STATIC
  src/files.cpp
  src/folder_lock.cpp
  src/run_status.cpp
  src/csv_table.cpp
  src/json_matrix.cpp
  src/frequency_cache.cpp
  src/wamit.cpp
  src/netcdf.cpp
  src/vtk.cpp
  src/run_folder.cpp
  src/transfer_table.cpp
)
target_include_directories(seabem_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(seabem_io PUBLIC seabem::core seabem::solver seabem::mesh Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt netCDF::netcdf)
add_library(seabem::io ALIAS seabem_io)
