hemuro_test(runtime_test SOURCES batch_test.cpp run_test.cpp LIBS hemuro nlohmann_json::nlohmann_json)
hemuro_test(parallel_test SOURCES asset_cache_test.cpp parallel_test.cpp LIBS hemuro)
