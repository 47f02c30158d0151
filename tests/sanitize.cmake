# The sanitizer tree (SEABEM_SANITIZE_TREE, labels sanitize and fuzz; CONTRIBUTING.md): the test
# sanitize_build configures and builds, beside this tree in sanitize/, a clang -O1 -g build with
# AddressSanitizer + UndefinedBehaviorSanitizer (-fno-sanitize-recover) of the fast test programs
# below, the seabem CLI and the libFuzzer targets of tests/fuzz; sanitize_<program> runs each of
# those programs there, sanitize_cli_errors the CLI's error paths, fuzz_<target> each fuzzer.
# Without clang++ the tests report SKIPPED (exit 77).
set(SEABEM_SANITIZE_PROGRAMS core_test mesh_io_test deck_test aqwa_deck_test outputs_integration_test
    run_resume_test mesh_remesh_test solver_compressed_test)
find_program(SEABEM_CLANGXX NAMES clang++ clang++-14)
set(tree ${CMAKE_BINARY_DIR}/sanitize)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cmake)
set(targets ${SEABEM_SANITIZE_PROGRAMS} seabem)
foreach(entry IN LISTS SEABEM_FUZZ_TARGETS)
  string(REGEX REPLACE ":.*" "" name "${entry}")
  list(APPEND targets fuzz_${name})
endforeach()
string(REPLACE ";" "|" targets "${targets}")

if(NOT SEABEM_CLANGXX)
  add_test(NAME sanitize_build COMMAND sh -c "echo 'SKIPPED: no clang++ (Debian: clang libclang-rt-dev libomp-dev)'; exit 77")
  set_tests_properties(sanitize_build PROPERTIES LABELS sanitize SKIP_RETURN_CODE 77)
  return()
endif()
add_test(NAME sanitize_build
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DBINARY=${tree} -DCXX=${SEABEM_CLANGXX}
                 -DGENERATOR=${CMAKE_GENERATOR} -DSHARED=${SEABEM_SHARED_DIR} -DTARGETS=${targets}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/build_tree.cmake)
# A cold build takes minutes on two cores and uses them both: nothing else runs beside it.
set_tests_properties(sanitize_build PROPERTIES LABELS sanitize FIXTURES_SETUP sanitize_tree TIMEOUT 3600
                     PROCESSORS 2)

set(sanitizer_env "ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
# The sanitizer tree keeps CGAL's debug assertions; CGAL 5.5's remeshing of a face range trips its
# own (next_on_patch_border, in edge collapses) on the curvature-adapted remeshing, which checks
# its result instead (mesh/src/remesh.cpp): that test runs in the release tree only.
set(filter_mesh_remesh_test "--gtest_filter=-MeshRemesh.CurvatureLimitsTheTurnBetweenPanels")
# The H-matrix, GMRES, UMFPACK and the compressed solve's small cases (the large comparisons
# against the dense solve run in the main tree).
set(filter_solver_compressed_test
    "--gtest_filter=HMatrix.*:Iterative.*:SolverCompressed.Gmres*:SolverCompressed.Automatic*")
foreach(program IN LISTS SEABEM_SANITIZE_PROGRAMS)
  add_test(NAME sanitize_${program} COMMAND ${CMAKE_COMMAND} -E env ${sanitizer_env} ${tree}/tests/${program}
                                                   --gtest_brief=1 ${filter_${program}})
  set_tests_properties(sanitize_${program} PROPERTIES LABELS sanitize FIXTURES_REQUIRED sanitize_tree TIMEOUT 900)
endforeach()
add_test(NAME sanitize_cli_errors COMMAND ${CMAKE_COMMAND} -E env ${sanitizer_env} bash
                                           ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh ${tree}/apps/seabem)
set_tests_properties(sanitize_cli_errors PROPERTIES LABELS sanitize FIXTURES_REQUIRED sanitize_tree TIMEOUT 900)

foreach(entry IN LISTS SEABEM_FUZZ_TARGETS)
  string(REPLACE ":" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 3 max_len)
  seabem_add_fuzz_run(NAME ${name} EXE ${tree}/tests/fuzz_${name} MAX_LEN ${max_len} FIXTURE sanitize_tree)
endforeach()
