# libFuzzer targets (SEABEM_FUZZ, clang): the deck parser, the AQWA reader and each mesh reader,
# built with -fsanitize=fuzzer,address,undefined (the libraries with the coverage instrumentation of
# -fsanitize=fuzzer-no-link, see the top-level CMakeLists.txt), and a bounded ctest run of each
# (label fuzz). The targets, their seeds and limits: tests/fuzz/targets.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cmake)
foreach(entry IN LISTS SEABEM_FUZZ_TARGETS)
  string(REPLACE ":" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 source)
  list(GET fields 2 extension)
  list(GET fields 3 max_len)
  add_executable(fuzz_${name} fuzz/${source})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(extension)
    target_compile_definitions(fuzz_${name} PRIVATE SEABEM_FUZZ_EXTENSION="${extension}")
    target_link_libraries(fuzz_${name} PRIVATE seabem_mesh_io)
  else()
    target_link_libraries(fuzz_${name} PRIVATE seabem_app)
  endif()
  seabem_add_fuzz_run(NAME ${name} EXE $<TARGET_FILE:fuzz_${name}> MAX_LEN ${max_len})
endforeach()
