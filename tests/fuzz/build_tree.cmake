# Configures and builds the sanitizer tree (ctest test sanitize_build, tests/sanitize.cmake):
#   cmake -DSOURCE=src -DBINARY=dir -DCXX=clang++ -DGENERATOR=Ninja -DSHARED=dir -DTARGETS=a|b|c -P build_tree.cmake
# clang, ASan + UBSan (SEABEM_SANITIZE) and the libFuzzer targets (SEABEM_FUZZ), -O1 -g with
# assertions on; no benchmarks. Builds TARGETS only, with $JOBS parallel jobs (default: the cores).
foreach(v SOURCE BINARY CXX GENERATOR SHARED TARGETS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "build_tree.cmake: -D${v}=... missing")
  endif()
endforeach()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX}
          -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" -DSEABEM_SANITIZE=ON
          -DSEABEM_FUZZ=ON -DSEABEM_SANITIZE_TREE=OFF -DSEABEM_BUILD_BENCH=OFF -DSEABEM_BUILD_PYTHON=OFF
          -DSEABEM_SHARED_DIR=${SHARED}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the sanitizer tree ${BINARY} failed")
endif()
string(REPLACE "|" ";" targets "${TARGETS}")
if(DEFINED ENV{JOBS})
  set(jobs $ENV{JOBS})
else()
  cmake_host_system_information(RESULT jobs QUERY NUMBER_OF_LOGICAL_CORES)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} -j ${jobs} --target ${targets} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the sanitizer tree ${BINARY} failed")
endif()
