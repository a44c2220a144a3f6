# config: scenario and robot model files (YAML) -> validated descriptions.
hemuro_layer(hemuro_config
  SOURCES model_file.cpp scenario_file.cpp scenario_name.cpp workload.cpp yaml_entry.cpp
  DEPENDS hemuro_planning hemuro_input yaml-cpp)
