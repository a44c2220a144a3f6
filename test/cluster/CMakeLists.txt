# Distributed runs: addresses, node faults and digests in-process; whole runs over loopback through the
# binary (`hemuro run --nodes N`, `hemuro node`), each bounded by its own deadline.
hemuro_test(cluster_test SOURCES cluster_test.cpp LIBS hemuro)
hemuro_test(cluster_nodes_test SOURCES nodes_test.cpp ../cli/cli_process.cpp LIBS hemuro util LABELS network)
target_include_directories(cluster_nodes_test PRIVATE ${PROJECT_SOURCE_DIR}/test/cli)
target_compile_definitions(cluster_nodes_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>"
                                                      HEMURO_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(cluster_nodes_test hemuro_cli)
