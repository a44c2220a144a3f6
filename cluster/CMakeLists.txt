# cluster: distributed runs over CAF's networking (io::middleman, BASP): the world node and its hub,
# robots nodes, node addresses, node faults, and the local launcher of `hemuro run --nodes N` with its relay.
hemuro_layer(hemuro_cluster
  SOURCES address.cpp basp_frame.cpp basp_guard.cpp launcher.cpp middleman.cpp node_chaos.cpp node_faults.cpp node_hub.cpp relay.cpp
          remote_journal.cpp robots_node.cpp scenario_digest.cpp
          tls.cpp world_node.cpp
  DEPENDS hemuro_runtime hemuro_actors hemuro_protocols hemuro_storage hemuro_config CAF::io CAF::openssl nlohmann_json::nlohmann_json spdlog::spdlog)
# The `hemuro` command runs its nodes through the nodes module (cluster/nodes_module.hpp), so that a run on
# one process loads neither CAF's networking nor OpenSSL.
if(HEMURO_MODULES)
  hemuro_front(hemuro_cluster_front SOURCES nodes_front.cpp DEPENDS hemuro_runtime CAF::core)
  hemuro_module(nodes SOURCES nodes_module.cpp LIBS hemuro)
endif()
