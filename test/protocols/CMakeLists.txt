hemuro_test(protocols_test SOURCES serialization_test.cpp LIBS hemuro)
