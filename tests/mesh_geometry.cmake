# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# Generators, waterline split, connectivity, quality (unit); hydrostatics and split against closed
# forms (verification); faceting-error rates (convergence).
seabem_add_test(NAME mesh_geometry_unit_test SOURCES mesh_geometry_unit_test.cpp
  LIBS seabem_mesh_geometry LABELS unit)
seabem_add_test(NAME mesh_geometry_test SOURCES mesh_geometry_test.cpp
  LIBS seabem_mesh_geometry LABELS verification)
seabem_add_test(NAME mesh_geometry_convergence_test SOURCES mesh_geometry_convergence_test.cpp
  LIBS seabem_mesh_geometry LABELS convergence)
# Hydrostatics of the shared reference meshes against the README volumes, Capytaine and Meshmagick.
seabem_add_test(NAME mesh_geometry_shared_test SOURCES mesh_geometry_shared_test.cpp
  LIBS seabem_mesh_geometry seabem_mesh_io LABELS crosscode)
# Mesh repair (CGAL PMP) on broken STL exports of hulls with a known clean form.
seabem_add_test(NAME mesh_repair_test SOURCES mesh_repair_test.cpp
  LIBS seabem_mesh_geometry seabem_mesh_io LABELS verification)
# Remeshing (CGAL isotropic remeshing): target size, features, waterline, volume convergence.
seabem_add_test(NAME mesh_remesh_test SOURCES mesh_remesh_test.cpp
  LIBS seabem_mesh_geometry LABELS verification)
