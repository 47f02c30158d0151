# Benchmarks of this area: seabem_add_bench(NAME ... SOURCES ... LIBS ...)
seabem_add_bench(NAME green_rankine_bench SOURCES green_rankine_bench.cpp
                 LIBS seabem_green seabem_green_deep seabem_mesh_io OpenMP::OpenMP_CXX)
