hemuro_test(optimize_test
  SOURCES schedule_test.cpp
  LIBS hemuro_optimize hemuro_planning)
