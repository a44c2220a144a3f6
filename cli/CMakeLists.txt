# The `hemuro` command-line tool, built as build/hemuro.
add_executable(hemuro_cli main.cpp arguments.cpp batch_command.cpp chaos_command.cpp compare_command.cpp check_commands.cpp
                          dashboard_session.cpp interrupt.cpp run_command.cpp settings.cpp terminal.cpp)
set_target_properties(hemuro_cli PROPERTIES OUTPUT_NAME hemuro RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(hemuro_cli PRIVATE hemuro CLI11::CLI11 hemuro_warnings)
