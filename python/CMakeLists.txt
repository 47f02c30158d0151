# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module `seabem` (docs/python.md): the extension _seabem (pybind11, Debian pybind11-dev)
# beside the pure-Python package files, assembled in BUILD/python/seabem so that
# PYTHONPATH=BUILD/python imports it from the build tree; `cmake --install` puts the same folder in
# the interpreter's dist-packages. Built for the report's interpreter (SEABEM_PYTHON, apps/), which
# must also import xarray and netCDF4.
execute_process(COMMAND ${SEABEM_PYTHON} -c "import numpy, xarray, netCDF4" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(WARNING "${SEABEM_PYTHON} lacks numpy, xarray or netCDF4: no Python module (Debian: python3-xarray "
                  "python3-netcdf4)")
  return()
endif()
set(Python3_EXECUTABLE ${SEABEM_PYTHON})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/seabem)
pybind11_add_module(_seabem
  src/module.cpp
  src/bind_mesh.cpp
  src/bind_green.cpp
  src/bind_spectra.cpp
  src/bind_run.cpp
)
target_link_libraries(_seabem PRIVATE seabem_app seabem::mesh seabem::green seabem::solver seabem::io fmt::fmt)
set_target_properties(_seabem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

set(python_files __init__.py _datasets.py)
foreach(f IN LISTS python_files)
  configure_file(seabem/${f} ${package_dir}/${f} COPYONLY)
endforeach()
set(SEABEM_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the build tree's module")

# Debian's interpreter reads /usr/lib/python3/dist-packages and, for other prefixes,
# PREFIX/lib/python3.X/dist-packages.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(SEABEM_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS _seabem LIBRARY DESTINATION ${SEABEM_PYTHON_INSTALL_DIR}/seabem)
foreach(f IN LISTS python_files)
  install(FILES seabem/${f} DESTINATION ${SEABEM_PYTHON_INSTALL_DIR}/seabem)
endforeach()
