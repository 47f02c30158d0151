# Test suite. Labels (CONTRIBUTING.md): unit, verification, crosscode, regression, convergence, examples,
# sanitize, fuzz.
# Each area keeps its tests in its own fragment below.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(seabem_test_support INTERFACE)
target_include_directories(seabem_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(seabem_test_support INTERFACE
  SEABEM_SHARED_DIR="${SEABEM_SHARED_DIR}"
  SEABEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SEABEM_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(seabem_test_support INTERFACE seabem::core GTest::gtest GTest::gtest_main Eigen3::Eigen)

# seabem_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS label ...)
function(seabem_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE seabem_test_support ${T_LIBS})
  # gtest_discover_tests (CMake 3.25) cannot pass a list-valued property, so several labels are
  # joined into one ("unit+verification"); `ctest -L verification` still selects it (-L is a regex).
  string(REPLACE ";" "+" label "${T_LABELS}")
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
endfunction()

include(core.cmake)
include(mesh_io.cmake)
include(mesh_geometry.cmake)
include(green_rankine.cmake)
include(green_deep.cmake)
include(green_finite.cmake)
include(solver.cmake)
include(strip.cmake)
include(loads.cmake)
include(spectra.cmake)
include(outputs.cmake)
include(apps.cmake)
include(report.cmake)
include(run.cmake)
include(python.cmake)
# libFuzzer targets (a clang tree with SEABEM_FUZZ), or the sanitizer tree that the ordinary tree's
# ctest builds and runs them in (labels sanitize, fuzz).
if(SEABEM_FUZZ)
  include(fuzz.cmake)
elseif(SEABEM_SANITIZE_TREE AND NOT SEABEM_SANITIZE)
  include(sanitize.cmake)
endif()
