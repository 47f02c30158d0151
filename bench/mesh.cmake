# Benchmarks of this area: seabem_add_bench(NAME ... SOURCES ... LIBS ...)
seabem_add_bench(NAME mesh_bench SOURCES mesh_bench.cpp LIBS seabem_mesh_geometry)
# The run with and without the mesh convergence study (MCNV).
seabem_add_bench(NAME run_bench SOURCES run_bench.cpp LIBS seabem_app)
