# End-to-end run tests (apps/run.cpp and its stages, apps/forward_speed.cpp; docs/motions.md).
seabem_add_test(NAME run_motions_test SOURCES run_motions_test.cpp LIBS seabem_app LABELS verification)
seabem_add_test(NAME run_forward_speed_test SOURCES run_forward_speed_test.cpp LIBS seabem_app LABELS unit verification)
seabem_add_test(NAME run_resume_test SOURCES run_resume_test.cpp LIBS seabem_app LABELS unit)
seabem_add_test(NAME run_crosscode_test SOURCES run_crosscode_test.cpp LIBS seabem_app LABELS crosscode)
seabem_add_test(NAME run_wigley_test SOURCES run_wigley_test.cpp LIBS seabem_app LABELS verification)
seabem_add_test(NAME run_mesh_convergence_test SOURCES run_mesh_convergence_test.cpp LIBS seabem_app
                LABELS verification)
# Post-processing cards, whole-body residual, SYMM, LIMS, multi-body DOF names, FSCO PANEL (run level).
seabem_add_test(NAME run_postprocessing_test SOURCES run_postprocessing_test.cpp LIBS seabem_app LABELS verification)
# The stages on made-up records: pairs per forward-speed method, signed equation of motion, natural
# frequencies, ILID, mass-distribution correction.
seabem_add_test(NAME run_stages_test SOURCES run_stages_test.cpp LIBS seabem_app LABELS unit)
# Resonance refinement on an analytic one-DOF oscillator (known m0), the bound, the detectors.
seabem_add_test(NAME refinement_test SOURCES refinement_test.cpp LIBS seabem_app LABELS unit verification)
# Client meshes with interior free-surface panels (WAMIT IRR = 1) and waterline float noise.
seabem_add_test(NAME run_free_surface_test SOURCES run_free_surface_test.cpp LIBS seabem_app LABELS verification)
# WAMIT .pot/.frc runs, REFP reference points, the damping semi-definiteness check.
seabem_add_test(NAME run_wamit_test SOURCES run_wamit_test.cpp LIBS seabem_app LABELS verification)
# Run-level fault tolerance: folder lock, earlier outputs, run.complete, interrupts, failed frequencies,
# cache checksum and relocation, memory refusal.
find_package(netCDF REQUIRED)
seabem_add_test(NAME run_faults_test SOURCES run_faults_test.cpp LIBS seabem_app netCDF::netcdf LABELS unit)
add_test(NAME cli_faults COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_faults.sh $<TARGET_FILE:seabem>)
# The same on real processes: signals, a concurrent run, ulimit -v / -f, a small tmpfs (mounted when
# root, else that part is skipped with a SKIP line).
set_tests_properties(cli_faults PROPERTIES LABELS unit)
# The bundled example deck (meshes/usvcat/usvcat.deck, about a minute on 2 cores): a hull in
# equilibrium, no equilibrium or mass warnings, whole-body residual < 1e-9, study's mass properties.
add_test(NAME example_usvcat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/example_usvcat_test.sh $<TARGET_FILE:seabem> ${CMAKE_SOURCE_DIR})
set_tests_properties(example_usvcat PROPERTIES LABELS examples TIMEOUT 1200)

# MPI: mpirun -np 2 / 3 gives a serial run's files, --resume under MPI, errors end every rank
# (docs/cluster.md).
add_test(NAME cli_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_mpi.sh $<TARGET_FILE:seabem>)
set_tests_properties(cli_mpi PROPERTIES LABELS verification TIMEOUT 900)
seabem_add_test(NAME run_sweep_test SOURCES run_sweep_test.cpp LIBS seabem_app LABELS verification)
