# config: scenario and robot model files (YAML) -> validated descriptions.
hemuro_layer(hemuro_config
  SOURCES fault_schedule.cpp model_file.cpp scenario_faults.cpp scenario_file.cpp yaml_entry.cpp
  DEPENDS hemuro_planning yaml-cpp)
