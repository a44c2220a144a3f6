hemuro_test(actors_test
  SOURCES charging_station_test.cpp fakes.cpp mission_owner_test.cpp robot_agent_test.cpp
  LIBS hemuro)
