hemuro_test(planning_test
  SOURCES allocation_test.cpp candidate_index_test.cpp battery_and_charging_test.cpp battery_pack_test.cpp charging_session_test.cpp mission_book_test.cpp robot_book_test.cpp work_log_test.cpp bid_rules_test.cpp decomposition_test.cpp estimate_test.cpp station_reach_test.cpp
  LIBS hemuro_planning GTest::gmock)
