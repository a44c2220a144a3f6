hemuro_test(report_test SOURCES report_test.cpp compare_report_test.cpp LIBS hemuro)
# report.html of a hospital run and of a batch in headless Chromium (skipped without chromium or node).
add_test(NAME report.pages_open_in_chromium_and_hold_the_data
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_check.sh $<TARGET_FILE:hemuro_cli> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(report.pages_open_in_chromium_and_hold_the_data PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
