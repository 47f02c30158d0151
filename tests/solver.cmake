# Tests of this area: seabem_add_test(NAME ... SOURCES ... LIBS ... LABELS ...)
# Solver chain with a test-only Rankine Green function (independent of green/).
seabem_add_test(NAME solver_rankine_test SOURCES solver_rankine_test.cpp
                LIBS seabem_solver LABELS unit verification)

# With the wave Green function: Hulme, Capytaine, identities, lid, RAOs (a few seconds).
seabem_add_test(NAME solver_wave_test SOURCES solver_wave_test.cpp
                LIBS seabem_solver LABELS verification crosscode)

# Full frequency sweeps against Capytaine (about a minute): ctest -L crosscode.
seabem_add_test(NAME solver_crosscode_test SOURCES solver_wave_test.cpp
                LIBS seabem_solver LABELS crosscode)
target_compile_definitions(solver_crosscode_test PRIVATE SEABEM_SOLVER_CROSSCODE_SWEEP)

# Against NEMOH and HAMS on the same catamaran mesh, within the peers' own spread (a few seconds).
seabem_add_test(NAME solver_peers_test SOURCES solver_peers_test.cpp LIBS seabem_solver seabem_mesh_io LABELS crosscode)

# Irregular frequency of a box barge (analytical position) with and without the lid.
seabem_add_test(NAME solver_lid_barge_test SOURCES solver_lid_barge_test.cpp LIBS seabem_solver seabem_mesh_geometry LABELS verification)

# Forward speed: zero-speed limit, symmetry, Timman-Newman, time reversal, Capytaine with speed.
seabem_add_test(NAME solver_speed_test SOURCES solver_speed_test.cpp LIBS seabem_solver seabem_mesh_io seabem_mesh_geometry LABELS verification crosscode)

# The solver on meshes made by seabem::remesh, against Hulme (docs/meshing.md).
seabem_add_test(NAME solver_remesh_test SOURCES solver_remesh_test.cpp LIBS seabem_solver seabem_mesh_geometry
                LABELS verification)

# Compressed operators: H-matrix, GMRES, UMFPACK, and the compressed solve against the dense one
# (docs/solver.md).
seabem_add_test(NAME solver_compressed_test SOURCES solver_compressed_test.cpp LIBS seabem_solver seabem_mesh_io
                LABELS verification)

# One frequency over MPI ranks with PETSc and MUMPS, on one rank against the dense solve
# (seabem/solver/distributed.hpp; several ranks: cli_mpi).
seabem_add_test(NAME solver_distributed_test SOURCES solver_distributed_test.cpp LIBS seabem_solver
                LABELS verification)
