hemuro_test(protocols_test SOURCES interfaces_test.cpp LIBS hemuro)
