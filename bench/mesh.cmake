# Benchmarks of this area: seabem_add_bench(NAME ... SOURCES ... LIBS ...)
seabem_add_bench(NAME mesh_bench SOURCES mesh_bench.cpp LIBS seabem_mesh_geometry)
