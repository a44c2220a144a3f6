hemuro_test(history_test SOURCES jsonl_test.cpp LIBS hemuro)
