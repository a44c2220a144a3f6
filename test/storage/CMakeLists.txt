hemuro_test(storage_test SOURCES journal_test.cpp journal_restore_test.cpp output_file_test.cpp
            LIBS hemuro_storage hemuro_planning)
