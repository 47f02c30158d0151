# Deck parser and CLI tests.
seabem_add_test(NAME deck_test SOURCES deck_test.cpp LIBS seabem_app LABELS unit)
add_test(NAME cli_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:seabem>)
set_tests_properties(cli_errors PROPERTIES LABELS unit)
add_test(NAME cli_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_commands.sh $<TARGET_FILE:seabem> ${SEABEM_SHARED_DIR})
set_tests_properties(cli_commands PROPERTIES LABELS verification SKIP_RETURN_CODE 77)
add_test(NAME cli_list_cards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_list_cards.sh $<TARGET_FILE:seabem> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_list_cards PROPERTIES LABELS unit)
