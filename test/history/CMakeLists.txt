hemuro_test(history_test SOURCES invariants_test.cpp jsonl_test.cpp live_feed_test.cpp robot_path_test.cpp thinning_test.cpp LIBS hemuro)
