# The libFuzzer targets of tests/fuzz, in one list for the tree that builds them (tests/fuzz.cmake)
# and for the tree that runs them from its sanitizer tree (tests/sanitize.cmake).
# Each entry: name:source:extension:max_len. A mesh target is mesh_fuzz.cpp compiled for one
# reader's file extension; each target's seeds are tests/fuzz/corpus/<name>/.
# STL covers our ASCII reader and binary STL (assimp); OFF is our reader; OBJ and PLY go through
# assimp (PLY after our header and ASCII face checks; assimp is not instrumented, so the fuzzer is
# blind inside it: these targets check the pre-validation and what we make of assimp's scene).
# max_len bounds an input in bytes (the seeds are smaller).
set(SEABEM_FUZZ_TARGETS
  deck:deck_fuzz.cpp::8192
  aqwa:aqwa_fuzz.cpp::16384
  mesh_gdf:mesh_fuzz.cpp:.gdf:4096
  mesh_nemoh:mesh_fuzz.cpp:.dat:4096
  mesh_hams:mesh_fuzz.cpp:.pnl:4096
  mesh_vtk:mesh_fuzz.cpp:.vtk:4096
  mesh_vtp:mesh_fuzz.cpp:.vtp:4096
  mesh_stl:mesh_fuzz.cpp:.stl:4096
  mesh_obj:mesh_fuzz.cpp:.obj:4096
  mesh_ply:mesh_fuzz.cpp:.ply:4096
  mesh_off:mesh_fuzz.cpp:.off:4096
)
# Seconds each target fuzzes in a ctest run (label fuzz), after replaying its seeds.
set(SEABEM_FUZZ_RUNS 40000 CACHE STRING "Inputs each libFuzzer target tries in ctest (label fuzz)")
# An upper bound on the time of a target (a slow machine then tries a prefix of the same inputs).
set(SEABEM_FUZZ_SECONDS 180 CACHE STRING "Seconds each libFuzzer target may run at most in ctest (label fuzz)")
# The mutation seed and the number of inputs: fixed, so that a ctest run (and CI) tries the same
# inputs every time on any machine and a failure is reproducible rather than a new find on some runs;
# seed 0 = a random seed each run (exploration: CONTRIBUTING.md, Fuzzing).
set(SEABEM_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the ctest fuzz runs (0: random)")

# seabem_add_fuzz_run(NAME name EXE path MAX_LEN n [FIXTURE fixture]): the ctest test fuzz_<name>:
# tests/fuzz/run_fuzzer.cmake copies the seeds to a work folder in the build tree and fuzzes for
# SEABEM_FUZZ_RUNS inputs (at most SEABEM_FUZZ_SECONDS) from seed SEABEM_FUZZ_SEED with libFuzzer's
# memory, time and size limits.
function(seabem_add_fuzz_run)
  cmake_parse_arguments(F "" "NAME;EXE;MAX_LEN;FIXTURE" "" ${ARGN})
  add_test(NAME fuzz_${F_NAME}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=${F_EXE} -DCORPUS=${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${F_NAME}
                   -DWORK=${CMAKE_BINARY_DIR}/fuzz-work/${F_NAME} -DSECONDS=${SEABEM_FUZZ_SECONDS} -DRUNS=${SEABEM_FUZZ_RUNS} -DSEED=${SEABEM_FUZZ_SEED}
                   -DMAX_LEN=${F_MAX_LEN} -P ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzzer.cmake)
  # The fuzzer's own -timeout (per input) and -max_total_time bound the run; this is the backstop.
  math(EXPR timeout "${SEABEM_FUZZ_SECONDS} + 300")
  set_tests_properties(fuzz_${F_NAME} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  if(F_FIXTURE)
    set_tests_properties(fuzz_${F_NAME} PROPERTIES FIXTURES_REQUIRED ${F_FIXTURE})
  endif()
endfunction()
