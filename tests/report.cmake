# Sea-state statistics (apps/statistics.hpp) and the HTML report (`seabem report`, docs/report.md).
# Statistics against hand results: unit RAO -> Hs/2, velocity/acceleration moments, point kinematics,
# sea-state table, cos^2 spreading integrals.
seabem_add_test(NAME report_statistics_test SOURCES report_statistics_test.cpp LIBS seabem_app LABELS unit verification)
# A tiny run (cylinder, 3 frequencies, cuts) -> statistics -> report.html rendered in headless Chromium
# at a 1400 px window: no console errors, every image decoded, the summary table = statistics.csv, a
# figure for every named cut, the warnings and natural periods of summary.json, the page < 1600 px
# wide (tests/report_html_check.py). Exit code 77 (SKIP) without chromium. Three reports of ~10 s of
# CPU each: the timeout leaves room for a loaded machine.
add_test(NAME report_html COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_html_test.sh $<TARGET_FILE:seabem> ${CMAKE_SOURCE_DIR})
set_tests_properties(report_html PROPERTIES LABELS examples SKIP_RETURN_CODE 77 TIMEOUT 900)
# The report's strip-theory section: a small catamaran by `seabem run` and `seabem strip`, then
# `seabem report` (tests/report_strip_test.sh): the section, its figures, and its table of
# significant motions equal to both runs' statistics.csv.
add_test(NAME report_strip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_strip_test.sh $<TARGET_FILE:seabem>)
set_tests_properties(report_strip PROPERTIES LABELS "verification" TIMEOUT 300)
