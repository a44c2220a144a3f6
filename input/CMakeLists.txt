# input: reading files that may be hostile (scenario, model and waypoints files) within limits.
# Static: physics' tests link it through hemuro_physics.
hemuro_layer(hemuro_input STATIC
  SOURCES machine_memory.cpp text_file.cpp yaml_file.cpp yaml_guard.cpp
  DEPENDS yaml-cpp)
