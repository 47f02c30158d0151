# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# seabem::core: dispersion relation, encounter frequency, Gauss-Legendre rules, DOF names and the
# CSV reader against closed forms, tabulated values and independent solves.
seabem_add_test(NAME core_test SOURCES core_test.cpp LIBS seabem::core LABELS unit verification)
