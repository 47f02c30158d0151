# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# Output writers of seabem::io (WAMIT numeric files, Capytaine-style NetCDF, VTK pressures) and the AQWA deck reader.
find_package(netCDF REQUIRED)
seabem_add_test(NAME outputs_wamit_test SOURCES outputs_wamit_test.cpp LIBS seabem::io LABELS unit)
seabem_add_test(NAME outputs_netcdf_test SOURCES outputs_netcdf_test.cpp LIBS seabem::io netCDF::netcdf LABELS unit)
seabem_add_test(NAME outputs_vtk_test SOURCES outputs_vtk_test.cpp LIBS seabem::io LABELS unit)
seabem_add_test(NAME aqwa_deck_test SOURCES aqwa_deck_test.cpp LIBS seabem_app LABELS unit)
seabem_add_test(NAME outputs_integration_test SOURCES outputs_integration_test.cpp LIBS seabem_app LABELS unit)
