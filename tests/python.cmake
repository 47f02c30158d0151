# The Python module (python/, docs/python.md) against the command line on the same inputs
# (tests/python/test_module.py), and an installed seabem used by a consumer project
# (tests/consumer/, label install).
if(TARGET _seabem)
  add_test(NAME python_module COMMAND ${SEABEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py)
  set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 600 PROCESSORS 2
                       ENVIRONMENT "PYTHONPATH=${SEABEM_PYTHON_MODULE_DIR};SEABEM_CLI=$<TARGET_FILE:seabem>;SEABEM_SOURCE=${CMAKE_SOURCE_DIR}")
else()
  add_test(NAME python_module COMMAND sh -c "echo 'SKIPPED: no Python module (see the configure warning)'; exit 77")
  set_tests_properties(python_module PROPERTIES LABELS python SKIP_RETURN_CODE 77)
endif()

# cmake --install into a temporary prefix, and a consumer of it (CMake, pkg-config, Python, CLI).
if(TARGET _seabem)
  add_test(NAME install_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${SEABEM_PYTHON} ${SEABEM_PYTHON_INSTALL_DIR} ${CMAKE_INSTALL_LIBDIR})
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 900 PROCESSORS 2)
endif()

# The Python examples (examples/python/): the barge deck run from Python (a copy in a temporary
# folder; the returned dataset must equal its NetCDF file) and the catamaran's hull-spacing sweep
# (quick: two spacings; the roll resonance must move up as the hulls move apart).
if(TARGET _seabem)
  add_test(NAME example_python
           COMMAND sh -c "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; cp '${CMAKE_SOURCE_DIR}'/meshes/barge/barge.deck '${CMAKE_SOURCE_DIR}'/meshes/barge/barge_closed.gdf $d/; \
cd $d; '${SEABEM_PYTHON}' '${CMAKE_SOURCE_DIR}'/examples/python/deck_run.py $d/barge.deck; \
'${SEABEM_PYTHON}' '${CMAKE_SOURCE_DIR}'/examples/python/hull_spacing_sweep.py --quick")
  set_tests_properties(example_python PROPERTIES LABELS examples TIMEOUT 900 PROCESSORS 2
                       ENVIRONMENT "PYTHONPATH=${SEABEM_PYTHON_MODULE_DIR}")
endif()
