hemuro_test(runtime_test SOURCES run_test.cpp LIBS hemuro nlohmann_json::nlohmann_json)
hemuro_test(parallel_test SOURCES parallel_test.cpp LIBS hemuro)
hemuro_test(compiled_world_run_test SOURCES compiled_world_run_test.cpp LIBS hemuro)
