# seabem — 3D panel-method wave diffraction-radiation code. GPL-3.0-or-later.
cmake_minimum_required(VERSION 3.20)
project(seabem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The static libraries also go into the Python module (a shared object): position-independent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

option(SEABEM_BUILD_TESTS "Build the test suite" ON)
option(SEABEM_BUILD_BENCH "Build the benchmarks" ON)
option(SEABEM_BUILD_PYTHON "Build the Python module (pybind11; python/)" ON)
option(SEABEM_NATIVE "Compile for the host CPU (-march=native)" OFF)
set(SEABEM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with reference meshes and peer results (tests skip, loudly, when absent)")

# Developers' rebuilds (several work trees, one cache): ccache when the machine has it.
find_program(SEABEM_CCACHE ccache)
if(SEABEM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SEABEM_CCACHE})
endif()

if(SEABEM_NATIVE)
  add_compile_options(-march=native)
endif()

# Sanitizers and fuzzing (CONTRIBUTING.md, "Sanitizers and fuzzing"). SEABEM_SANITIZE builds
# everything with ASan + UBSan, undefined behaviour fatal. SEABEM_FUZZ (clang) adds libFuzzer's
# coverage instrumentation to everything and builds the targets of tests/fuzz. The ordinary tree
# leaves both off and, with SEABEM_SANITIZE_TREE, its ctest builds such a tree beside it.
option(SEABEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEABEM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies SEABEM_SANITIZE)" OFF)
option(SEABEM_SANITIZE_TREE "ctest builds a clang ASan + UBSan tree and runs the fuzzers and fast tests in it" ON)
if(SEABEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEABEM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SEABEM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SEABEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(green)
add_subdirectory(solver)
add_subdirectory(strip)
add_subdirectory(loads)
add_subdirectory(spectra)
add_subdirectory(io)
add_subdirectory(apps)
if(SEABEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# cmake --install: the CLI, the libraries and their headers, seabemConfig.cmake, seabem.pc.
include(cmake/install.cmake)

if(SEABEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEABEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
