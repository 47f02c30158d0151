# Strip theory against the panel method on the catamaran, one frequency and heading.
seabem_add_bench(NAME strip_bench SOURCES strip_bench.cpp LIBS seabem_strip seabem_solver)
