# Solver benchmarks: one frequency on the catamaran meshes (full / xz / xz+yz), LU backends.
seabem_add_bench(NAME solver_bench SOURCES solver_bench.cpp LIBS seabem_solver)
# Dense vs compressed operators against N (issue 17).
seabem_add_bench(NAME compressed_bench SOURCES compressed_bench.cpp LIBS seabem_solver seabem_mesh_geometry)
