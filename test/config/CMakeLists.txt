hemuro_test(config_test SOURCES parameters_test.cpp scenario_file_test.cpp sweep_test.cpp LIBS hemuro)
