# Runs one libFuzzer target from a copy of its seed corpus (ctest label fuzz, tests/fuzz/targets.cmake):
#   cmake -DFUZZER=exe -DCORPUS=seeds -DWORK=folder -DSECONDS=n -DRUNS=r -DSEED=s -DMAX_LEN=bytes -P run_fuzzer.cmake
# WORK is emptied first and then holds corpus/ (the seeds plus what the fuzzer found new), tmp/ (the
# targets' scratch files: TMPDIR points there) and, after a failure, the crashing input in
# artifacts/. Limits: 2 GB of memory, 10 s per input. Leaks inside third-party libraries are
# suppressed by lsan.supp (each one named there).
foreach(v FUZZER CORPUS WORK SECONDS RUNS SEED MAX_LEN)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT EXISTS "${FUZZER}")
  message(FATAL_ERROR "fuzzer ${FUZZER} was not built")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/tmp" "${WORK}/artifacts")
file(GLOB seeds "${CORPUS}/*")
if(NOT seeds)
  message(FATAL_ERROR "no seed inputs in ${CORPUS}")
endif()
file(COPY ${seeds} DESTINATION "${WORK}/corpus")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env TMPDIR=${WORK}/tmp
          "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
          "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp"
          ${FUZZER} -seed=${SEED} -runs=${RUNS} -max_total_time=${SECONDS} -rss_limit_mb=2048 -timeout=10 -max_len=${MAX_LEN}
          -artifact_prefix=${WORK}/artifacts/ -print_final_stats=1 ${WORK}/corpus
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB found "${WORK}/artifacts/*")
  message(FATAL_ERROR "${FUZZER} failed (${rc}); the input: ${found}. Reproduce with `${FUZZER} FILE`; once "
                      "fixed, add the input to ${CORPUS}/ as a regression seed (CONTRIBUTING.md, Fuzzing).")
endif()
