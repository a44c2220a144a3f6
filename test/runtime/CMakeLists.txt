hemuro_test(runtime_test SOURCES run_test.cpp LIBS hemuro nlohmann_json::nlohmann_json)
