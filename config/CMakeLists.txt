# config: scenario and robot model files (YAML) -> validated descriptions.
hemuro_layer(hemuro_config
  SOURCES fault_schedule.cpp memory_estimate.cpp model_file.cpp parameter_effects.cpp parameters.cpp reference_results.cpp scenario_faults.cpp scenario_file.cpp
          scenario_name.cpp sweep.cpp workload.cpp yaml_entry.cpp
  DEPENDS hemuro_planning hemuro_input yaml-cpp)
