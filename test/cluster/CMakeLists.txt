# Distributed runs: addresses, node faults, digests and the relay in-process; whole runs over loopback through the
# binary (`hemuro run --nodes N`, `hemuro node`), each bounded by its own deadline.
hemuro_test(cluster_test SOURCES cluster_test.cpp relay_test.cpp LIBS hemuro)
hemuro_test(cluster_nodes_test SOURCES nodes_test.cpp ../cli/cli_process.cpp LIBS hemuro util LABELS network)
target_include_directories(cluster_nodes_test PRIVATE ${PROJECT_SOURCE_DIR}/test/cli)
target_compile_definitions(cluster_nodes_test PRIVATE HEMURO_CLI="$<TARGET_FILE:hemuro_cli>"
                                                      HEMURO_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(cluster_nodes_test hemuro_cli)

# Bad flags and addresses of distributed runs: a clear message naming what is wrong, exit 1.
set(HEMURO_CLI $<TARGET_FILE:hemuro_cli>)
hemuro_cli_test(node_without_role FAILS ARGS node scenarios/empty.yaml
                EXPECT "node: give --listen \\[HOST:\\]PORT \\(the world node\\) or --join HOST:PORT \\(a robots node\\)")
hemuro_cli_test(node_bad_port FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:0 --robots Robo0
                EXPECT "--join '127.0.0.1:0': port '0' is not a number from 1 to 65535")
hemuro_cli_test(node_bad_host FAILS ARGS node scenarios/empty.yaml --listen 1:2:3
                EXPECT "--listen '1:2:3': an IPv6 host goes in brackets")
hemuro_cli_test(node_robots_with_seed FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000 --robots Robo0 --seed 3
                EXPECT "--seed: only the world node \\(--listen\\) takes it")
hemuro_cli_test(node_role_mismatch FAILS ARGS node scenarios/empty.yaml --role world --join 127.0.0.1:4000
                EXPECT "--role world: a world node listens \\(--listen\\)")
hemuro_cli_test(node_unknown_robot FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000 --robots Zeus
                EXPECT "--robots: 'Zeus' is not a robot of the scenario")
hemuro_cli_test(node_no_robots FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000
                EXPECT "--robots: a node that joins hosts at least one robot, owner \\(--owners\\) or station \\(--stations\\)")
hemuro_cli_test(node_unknown_owner FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000 --owners Robo0
                EXPECT "--owners: 'Robo0' owns no mission of the scenario")
hemuro_cli_test(node_world_unknown_owner FAILS ARGS node scenarios/empty.yaml --listen 127.0.0.1:0 --realtime=10 --owners Nobody
                EXPECT "--owners: 'Nobody' owns no mission of the scenario")
hemuro_cli_test(nodes_owners_node_too_few FAILS ARGS run scenarios/empty.yaml --nodes 2 --owners-node --realtime=10
                EXPECT "--owners-node: needs --nodes 3 or more")
hemuro_cli_test(owners_node_without_nodes FAILS ARGS run scenarios/empty.yaml --owners-node
                EXPECT "--owners-node: needs --nodes N")
hemuro_cli_test(node_robots_list FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000 --robots Robo0,,Robo1
                EXPECT "--robots 'Robo0,,Robo1': expected names separated by commas")
hemuro_cli_test(nodes_too_many FAILS ARGS run scenarios/empty.yaml --nodes 4 --realtime=10
                EXPECT "--nodes 4: the scenario has 2 robots, so at most 3 nodes")
hemuro_cli_test(nodes_virtual_time FAILS ARGS run scenarios/empty.yaml --nodes 3
                EXPECT "--nodes: distributed runs are in real time: add --realtime")
hemuro_cli_test(nodes_unknown_node_fault FAILS ARGS run scenarios/empty.yaml --nodes 3 --realtime=10 --node-fault "kill node9 at 3"
                EXPECT "--node-fault 'kill node9 at 3': no node named 'node9' \\(node1 to node2\\)")
hemuro_cli_test(node_unknown_station FAILS ARGS node scenarios/empty.yaml --join 127.0.0.1:4000 --stations Nowhere
                EXPECT "--stations: 'Nowhere' is not a station of the scenario")
hemuro_cli_test(nodes_stations_node_too_few FAILS ARGS run scenarios/empty.yaml --nodes 2 --stations-node --realtime=10
                EXPECT "--stations-node: needs --nodes 3 or more")
hemuro_cli_test(stations_node_without_nodes FAILS ARGS run scenarios/empty.yaml --stations-node
                EXPECT "--stations-node: needs --nodes N")
hemuro_cli_test(nodes_cut_of_the_owners_node FAILS ARGS run scenarios/empty.yaml --nodes 3 --owners-node --realtime=10 --node-fault "cut owners at 3"
                EXPECT "--node-fault 'cut owners at 3': a cut is made on a robots node's link")
hemuro_cli_test(nodes_owners_fault_without_owners_node FAILS ARGS run scenarios/empty.yaml --nodes 3 --realtime=10 --node-fault "kill owners at 3"
                EXPECT "--node-fault 'kill owners at 3': no node named 'owners' \\(node1 to node2\\)")
hemuro_cli_test(nodes_bad_node_fault FAILS ARGS run scenarios/empty.yaml --nodes 3 --realtime=10 --node-fault "explode node1 at 3"
                EXPECT "unknown node fault 'explode' \\(kill, stop, cut\\)")
hemuro_cli_test(node_cut_by_hand FAILS ARGS node scenarios/empty.yaml --listen 0 --realtime=10 --node-fault "cut node1 at 3"
                EXPECT "--node-fault 'cut node1 at 3': a cut is made by the relay of `hemuro run --nodes`")
hemuro_cli_test(node_fault_without_nodes FAILS ARGS run scenarios/empty.yaml --node-fault "kill node1 at 3"
                EXPECT "--node-fault: needs --nodes N")
hemuro_cli_test(nodes_fault_on_remote_robot FAILS ARGS run scenarios/empty.yaml --nodes 3 --realtime=10 --fault "crash Robo0 at 3"
                EXPECT "--fault 'crash Robo0 at 3': Robo0 runs on a robots node")
hemuro_cli_test(nodes_tls_missing FAILS ARGS run scenarios/empty.yaml --nodes 3 --realtime=10 --tls no/such/folder
                EXPECT "--tls no/such/folder: not a folder")

# Node chaos: 50 random schedules of kills, stops and cuts (partitions through the launcher's relay, for
# good or healed, then rejoined), each a real-time distributed run at F = 20, 4 at once (they mostly
# wait on the clock). Any schedule that breaks an invariant or fails to run makes it fail.
hemuro_cli_test(chaos_nodes_empty_50 ARGS chaos scenarios/empty.yaml --nodes 3 --runs 50 --jobs 4 --seed 5 --realtime 20
                --out ${CMAKE_CURRENT_BINARY_DIR}/chaos_nodes EXPECT "\nviolations 0\n")
set_tests_properties(cli.chaos_nodes_empty_50 PROPERTIES LABELS network TIMEOUT 600)
# With the owners on a node of their own, killed or stopped in half the schedules (their failover).
hemuro_cli_test(chaos_nodes_owners_node ARGS chaos scenarios/empty.yaml --nodes 4 --owners-node --runs 12 --jobs 4 --seed 7
                --realtime 20 --out ${CMAKE_CURRENT_BINARY_DIR}/chaos_nodes_owners EXPECT "faults_injected (kill|stop)[^\n]*\n(.|\n)*\nviolations 0\n")
set_tests_properties(cli.chaos_nodes_owners_node PROPERTIES LABELS network TIMEOUT 600)
hemuro_cli_test(chaos_owners_node_without_nodes FAILS ARGS chaos scenarios/empty.yaml --owners-node --runs 1
                EXPECT "--owners-node: needs --nodes N")
hemuro_cli_test(chaos_nodes_too_few FAILS ARGS chaos scenarios/empty.yaml --nodes 4
                EXPECT "--nodes 4: node chaos needs at least 2 robots nodes")
