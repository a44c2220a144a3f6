// The nodes module's entry (cluster/nodes_module.hpp).
#include "cluster/nodes_module.hpp"

#include "modules/module_entry.hpp"
#include "runtime/interrupt.hpp"

namespace {
const hemuro::cluster::NodesModule table{&hemuro::cluster::run_world_node, &hemuro::cluster::run_robots_node,
                                         &hemuro::cluster::tls_files, &hemuro::runtime::use_interrupt_flag};
}

HEMURO_MODULE_ENTRY(table)
