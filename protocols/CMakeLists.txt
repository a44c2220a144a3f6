# protocols: every conversation between actors, one header each: its messages
# (with inspect overloads), its typed interfaces and its state diagram.
hemuro_layer(hemuro_protocols
  SOURCES registry.cpp types.cpp
  DEPENDS hemuro_planning hemuro_history CAF::core)
