// The nodes module's entry (cluster/nodes_module.hpp).
#include "cluster/nodes_module.hpp"

#include "modules/module_entry.hpp"

namespace {
const hemuro::cluster::NodesModule table{&hemuro::cluster::run_world_node, &hemuro::cluster::run_robots_node,
                                         &hemuro::cluster::tls_files};
}

HEMURO_MODULE_ENTRY(table)
