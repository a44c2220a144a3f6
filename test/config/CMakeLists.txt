hemuro_test(config_test SOURCES scenario_file_test.cpp LIBS hemuro)
