hemuro_test(config_test SOURCES scenario_file_test.cpp hostile_files_test.cpp LIBS hemuro)
