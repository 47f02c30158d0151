# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# Rankine panel integrals (closed forms, gradients, far-field switch, jumps, Gauss theorem).
seabem_add_test(NAME green_rankine_test SOURCES green_rankine_test.cpp
                LIBS seabem_green_rankine LABELS unit verification)
# The composite with test-only wave terms (links only the composite, not the wave-term engines).
seabem_add_test(NAME green_composite_test SOURCES green_composite_test.cpp
                LIBS seabem_green OpenMP::OpenMP_CXX LABELS unit verification convergence)
# The composite with the real deep-water wave term (needs wave_deep.cpp).
seabem_add_test(NAME green_composite_deep_test SOURCES green_composite_deep_test.cpp
                LIBS seabem_green seabem_green_deep LABELS verification convergence)
# make_green_function with the real wave terms (deep and finite depth).
seabem_add_test(NAME green_factory_test SOURCES green_factory_test.cpp LIBS seabem_green LABELS unit verification)
# End-to-end Green-function check against Capytaine on the hemisphere (in-test dense solve; the
# meshes through the mesh module's reader).
seabem_add_test(NAME green_hemisphere_crosscode_test SOURCES green_hemisphere_crosscode_test.cpp
                LIBS seabem_green seabem_mesh_io LABELS crosscode)
