# Solver benchmarks: one frequency on the catamaran meshes (full / xz / xz+yz), LU backends.
seabem_add_bench(NAME solver_bench SOURCES solver_bench.cpp LIBS seabem_solver)
# Dense vs compressed operators against N.
seabem_add_bench(NAME compressed_bench SOURCES compressed_bench.cpp LIBS seabem_solver seabem_mesh_geometry)
# In-house H-matrix vs the hmat-oss library (Debian libhmat-oss-dev) on the same matrix.
seabem_add_bench(NAME hmat_oss_bench SOURCES hmat_oss_bench.cpp LIBS seabem_solver seabem_mesh_geometry)
