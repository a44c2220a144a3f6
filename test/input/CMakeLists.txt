# The input layer and the readers that inherit its limits.
hemuro_test(input_test SOURCES input_test.cpp LIBS hemuro)
