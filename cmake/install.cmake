# SPDX-License-Identifier: GPL-3.0-or-later
# `cmake --install BUILD [--prefix P]`: the seabem CLI, the module libraries (static) with their
# public headers, a CMake package (find_package(seabem): imported targets seabem::core,
# seabem::mesh, seabem::green, seabem::solver, seabem::loads, seabem::spectra, seabem::io), a
# pkg-config file (seabem.pc) and the Python module (python/CMakeLists.txt). docs/library.md.
include(CMakePackageConfigHelpers)

# Exported names: seabem::<module> as inside this tree; the parts of mesh and green by their part.
set(seabem_exported
  seabem_core:core seabem_mesh_core:mesh_core seabem_mesh_io:mesh_io seabem_mesh_geometry:mesh_geometry
  seabem_mesh:mesh seabem_green_rankine:green_rankine seabem_green_deep:green_deep
  seabem_green_finite:green_finite seabem_green:green seabem_solver:solver seabem_strip:strip seabem_loads:loads
  seabem_spectra:spectra seabem_io:io)
set(seabem_targets "")
foreach(entry IN LISTS seabem_exported)
  string(REPLACE ":" ";" pair "${entry}")
  list(GET pair 0 target)
  list(GET pair 1 name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  list(APPEND seabem_targets ${target})
endforeach()

install(TARGETS seabem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${seabem_targets} EXPORT seabemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(module IN ITEMS core mesh green solver strip loads spectra io)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(FILES ${CMAKE_BINARY_DIR}/core/generated/seabem/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seabem)

set(seabem_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/seabem)
install(EXPORT seabemTargets NAMESPACE seabem:: DESTINATION ${seabem_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/seabemConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/seabemConfig.cmake INSTALL_DESTINATION ${seabem_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/seabemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/seabemConfig.cmake ${CMAKE_BINARY_DIR}/cmake/seabemConfigVersion.cmake
        DESTINATION ${seabem_cmake_dir})

# seabem.pc: the libraries are static, so Libs carries what they link (resolved here, at configure).
set(seabem_pc_libs "-lseabem_io -lseabem_loads -lseabem_strip -lseabem_solver -lseabem_green -lseabem_green_finite \
-lseabem_green_deep -lseabem_green_rankine -lseabem_spectra -lseabem_mesh_geometry -lseabem_mesh_io \
-lseabem_mesh_core -lseabem_core")
set(seabem_pc_deps "")
foreach(lib IN LISTS SEABEM_SOLVER_LINK LAPACK_LIBRARIES BLAS_LIBRARIES)
  string(APPEND seabem_pc_deps " ${lib}")
endforeach()
string(APPEND seabem_pc_deps " -lhmat -lumfpack -lnetcdf -lassimp -lgmp -lmpfr -lfmt -fopenmp")
# Relocatable: the prefix is found from the .pc file's own folder.
file(RELATIVE_PATH seabem_pc_up /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_CURRENT_LIST_DIR}/seabem.pc.in ${CMAKE_BINARY_DIR}/cmake/seabem.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/cmake/seabem.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# A Debian package of the same install (cpack -G DEB in the build folder), at the configured prefix:
# configure with -DCMAKE_INSTALL_PREFIX=/usr for Debian's own places (lib/<multiarch>,
# lib/python3/dist-packages).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME seabem)
set(CPACK_PACKAGE_CONTACT "seabem developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D panel-method wave diffraction-radiation code for ships and catamarans")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-numpy, python3-xarray, python3-netcdf4")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
include(CPack)
