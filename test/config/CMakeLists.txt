hemuro_test(config_test SOURCES hostile_files_test.cpp parameter_effects_test.cpp parameters_test.cpp scenario_file_test.cpp sweep_test.cpp
            LIBS hemuro)
