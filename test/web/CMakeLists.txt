# cpp-httplib's client plays the browsers and the hostile clients.
hemuro_test(web_test SOURCES access_test.cpp dashboard_test.cpp event_log_test.cpp http_request_test.cpp http_server_test.cpp
            intake_gate_test.cpp page_requests_test.cpp raw_client.cpp scene_test.cpp LIBS hemuro nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
# The dashboard in headless Chromium: a live run steered from the page, then its replay
# (skipped without chromium, node or npm's registry).
add_test(NAME web.dashboard_steers_a_run_in_chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run_check.sh $<TARGET_FILE:hemuro_cli> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(web.dashboard_steers_a_run_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
