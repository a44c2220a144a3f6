# The `hemuro` command-line tool.
add_executable(hemuro_cli main.cpp check_commands.cpp run_command.cpp terminal.cpp)
set_target_properties(hemuro_cli PROPERTIES OUTPUT_NAME hemuro)
target_link_libraries(hemuro_cli PRIVATE hemuro CLI11::CLI11 hemuro_warnings)
