# The seabem executable: the CLI, the deck parsers and the stages of a run (the files: seabem::io).
find_package(CLI11 REQUIRED)
add_library(seabem_app STATIC
  deck.cpp
  wamit_input.cpp
  reference_point.cpp
  mesh_pipeline.cpp
  aqwa_deck.cpp
  bodies.cpp
  checks.cpp
  progress.cpp
  interrupt.cpp
  memory.cpp
  database.cpp
  motion_system.cpp
  wave_pairs.cpp
  motions.cpp
  mass_correction.cpp
  sectional_loads.cpp
  statistics.cpp
  roll_linearisation.cpp
  run_tables.cpp
  run_documents.cpp
  report.cpp
  refinement.cpp
  mesh_convergence.cpp
  cluster.cpp
  run.cpp
  run_deck.cpp
  strip_run.cpp
  strip_nonlinear.cpp
  sweep.cpp
)
target_include_directories(seabem_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seabem_app PUBLIC seabem::mesh seabem::solver seabem::strip seabem::loads seabem::io Eigen3::Eigen fmt::fmt
                      nlohmann_json::nlohmann_json)
# MPI (OpenMPI): frequencies over ranks (cluster.cpp, docs/cluster.md).
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(seabem_app PRIVATE MPI::MPI_CXX OpenMP::OpenMP_CXX BLAS::BLAS)
# Sea-state statistics and the HTML report (docs/report.md): the report script is embedded into the
# library at build time, so a fresh clone needs no installed script.
target_link_libraries(seabem_app PUBLIC seabem::spectra)
set(SEABEM_REPORT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/seabem_report_script.hpp)
add_custom_command(OUTPUT ${SEABEM_REPORT_HEADER}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/report/seabem_report.py -DOUTPUT=${SEABEM_REPORT_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/report/embed.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/seabem_report.py ${CMAKE_CURRENT_SOURCE_DIR}/report/embed.cmake
  COMMENT "Embedding apps/report/seabem_report.py")
target_sources(seabem_app PRIVATE ${SEABEM_REPORT_HEADER})
# The report's interpreter: the first Python 3 that imports numpy and matplotlib, the one CMake
# finds or else Debian's (-DSEABEM_PYTHON=... chooses; at run time the environment variable
# SEABEM_PYTHON or `seabem report --python` does).
if(NOT SEABEM_PYTHON)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  find_program(SEABEM_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  set(found "")
  foreach(candidate IN ITEMS ${Python3_EXECUTABLE} ${SEABEM_DEBIAN_PYTHON})
    execute_process(COMMAND ${candidate} -c "import numpy, matplotlib" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(found ${candidate})
      break()
    endif()
  endforeach()
  if(NOT found)
    message(WARNING "no Python 3 with numpy and matplotlib found: the report will need SEABEM_PYTHON")
    set(found python3)
  endif()
  set(SEABEM_PYTHON ${found} CACHE FILEPATH "Python 3 with numpy and matplotlib for the report")
endif()
message(STATUS "report interpreter: ${SEABEM_PYTHON}")
configure_file(report/python.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/seabem_python.hpp @ONLY)
target_include_directories(seabem_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(seabem
  main.cpp
  cli_mesh.cpp
  cli_green.cpp
  cli_run.cpp
  cli_report.cpp
)
target_link_libraries(seabem PRIVATE seabem_app seabem::mesh seabem::green seabem::solver CLI11::CLI11 OpenMP::OpenMP_CXX
                      nlohmann_json::nlohmann_json fmt::fmt)
