# The `hemuro` command-line tool, built as build/hemuro.
add_executable(hemuro_cli main.cpp arguments.cpp batch_command.cpp batch_options.cpp merge_command.cpp slurm_command.cpp chaos_command.cpp compare_command.cpp check_commands.cpp
                          dashboard_session.cpp interrupt.cpp run_command.cpp settings.cpp terminal.cpp)
set_target_properties(hemuro_cli PROPERTIES OUTPUT_NAME hemuro RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The modules' fronts come before `hemuro`, so that the modules' own code (and its libraries: --as-needed) stays
# out of the command (cmake/HemuroModules.cmake); the modules are built with it.
get_property(fronts GLOBAL PROPERTY HEMURO_FRONTS)
get_property(modules GLOBAL PROPERTY HEMURO_MODULES)
target_link_libraries(hemuro_cli PRIVATE ${fronts} hemuro CLI11::CLI11 hemuro_warnings)
target_link_options(hemuro_cli PRIVATE -Wl,--as-needed)
add_dependencies(hemuro_cli ${modules})
install(TARGETS hemuro_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
