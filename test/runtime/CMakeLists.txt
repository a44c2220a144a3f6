hemuro_test(runtime_test SOURCES run_test.cpp LIBS hemuro nlohmann_json::nlohmann_json)
hemuro_test(parallel_test SOURCES parallel_test.cpp LIBS hemuro)
hemuro_test(faults_test SOURCES faults_test.cpp LIBS hemuro)
hemuro_test(realtime_test SOURCES realtime_test.cpp LIBS hemuro LABELS realtime)
