// The nodes of a distributed run in the `hemuro` command: from the nodes module (cluster/nodes_module.hpp),
// so that CAF's networking and OpenSSL are loaded only by a process that runs a node.
#include "cluster/nodes_module.hpp"

#include "modules/module.hpp"
#include "runtime/interrupt.hpp"

namespace hemuro::cluster {

namespace {

// The module, told of the command's interrupt flag: a signal to the command stops the node's run.
const NodesModule& nodes(const char* what) {
  const auto& module = modules::table<NodesModule>("nodes", what);
  module.use_interrupt_flag(runtime::interrupt_flag());
  return module;
}

} // namespace

WorldNodeResult run_world_node(const runtime::PreparedRun& run, runtime::RunOptions options, const WorldNodeOptions& node) {
  return nodes("a world node (CAF's networking)").run_world_node(run, std::move(options), node);
}

RobotsNodeEnd run_robots_node(const runtime::PreparedRun& run, const RobotsNodeOptions& options) {
  return nodes("a robots node (CAF's networking)").run_robots_node(run, options);
}

TlsFiles tls_files(const std::filesystem::path& dir) { return nodes("--tls (CAF's OpenSSL module)").tls_files(dir); }

} // namespace hemuro::cluster
