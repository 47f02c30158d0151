# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# Mesh readers/writers. Tests on the shared meshes skip loudly when SEABEM_SHARED_DIR is absent.
seabem_add_test(NAME mesh_io_test SOURCES mesh_io_test.cpp LIBS seabem_mesh_io LABELS unit)
