hemuro_test(actors_test
  SOURCES battery_manager_test.cpp charging_station_test.cpp fakes.cpp mission_owner_test.cpp robot_agent_test.cpp
          supervisor_test.cpp
  LIBS hemuro LABELS actors)
