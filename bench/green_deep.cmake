# Benchmarks of this area: seabem_add_bench(NAME ... SOURCES ... LIBS ...)
seabem_add_bench(NAME green_deep_bench SOURCES green_deep_bench.cpp LIBS seabem_green_deep seabem_mesh_io)
