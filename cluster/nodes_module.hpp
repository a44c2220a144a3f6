#pragma once
// The nodes module (libhemuro_nodes.so, modules/module.hpp): the nodes of a distributed run, over CAF's
// networking (io::middleman, BASP) and its OpenSSL module. The `hemuro` command opens it only to run a
// node (`hemuro node`, which `run --nodes` and `chaos --nodes` start) or to check --tls files
// (nodes_front.cpp), so that libcaf_io, libcaf_openssl and OpenSSL are not loaded otherwise; its entry is
// nodes_module.cpp. The launcher (launcher.hpp), the relay and node chaos need no module.

#include "cluster/robots_node.hpp"
#include "cluster/tls.hpp"
#include "cluster/world_node.hpp"

#include <atomic>
#include <filesystem>

namespace hemuro::cluster {

struct NodesModule {
  WorldNodeResult (*run_world_node)(const runtime::PreparedRun& run, runtime::RunOptions options,
                                    const WorldNodeOptions& node);
  RobotsNodeEnd (*run_robots_node)(const runtime::PreparedRun& run, const RobotsNodeOptions& options);
  TlsFiles (*tls_files)(const std::filesystem::path& dir);
  void (*use_interrupt_flag)(std::atomic<bool>* flag) noexcept;  // the command's (runtime/interrupt.hpp)
};

} // namespace hemuro::cluster
