# seabem::strip: the 2-D Green functions (deep: its integral definition; finite depth: John's series)
# and their boundary conditions, the close-fit radiation of semicircles (closed-form limits, energy, reciprocity,
# convergence) and of twin sections.
seabem_add_test(NAME strip_section_test SOURCES strip_section_test.cpp LIBS seabem::strip LABELS verification)
seabem_add_test(NAME strip_hull_test SOURCES strip_hull_test.cpp LIBS seabem::strip seabem::mesh seabem::solver LABELS verification crosscode)
seabem_add_test(NAME strip_wigley_test SOURCES strip_wigley_test.cpp LIBS seabem::strip seabem::solver LABELS verification)
seabem_add_test(NAME strip_depth_test SOURCES strip_depth_test.cpp LIBS seabem::strip LABELS verification)
seabem_add_test(NAME strip_nonlinear_test SOURCES strip_nonlinear_test.cpp LIBS seabem::strip seabem::mesh LABELS verification)
