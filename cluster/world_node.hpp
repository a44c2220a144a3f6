#pragma once
// The world node of a distributed run: the run as `hemuro run` assembles it (runtime/run.hpp: the
// recorder, the world, the services, the stations, the owners it hosts, the fault injector, and the
// robots it is given to host), its hub published at --listen for the other nodes, in scaled real time.
//
//   1. publish the hub at the address; write the port to `port_file` (port 0 picks a free one)
//   2. wait, at most `join_timeout`, until every robot and owner of the scenario has a node (the world
//      node's own or a joined one); else stop, naming those without one. The owners it leaves to other
//      nodes it holds as standbys: their journals are kept here (protocols/cluster.hpp), and when their
//      node is lost they start here and replay them
//   3. start the clock, spawn the run's actors, welcome the nodes (their robots start then)
//   4. drive the run as a single-process run is driven; lost nodes' robots are traced down; when no
//      robot is left on any node and none rejoins within the join timeout, the run ends (nodes_lost)
//   5. at the end, tell every node (EndNode), wait up to 3 s for them, collect the history and write
//      the run's outputs (events.log, missions.csv, summary.json, history.jsonl, journal/) and
//      nodes.json (every node, its robots, its state, when it was lost and how soon that was seen)
//
// Time: every node runs CAF's threaded scheduler against its own steady clock, anchored to the world
// node's origin given on the system clock; simulated time is wall time since that origin times the
// factor. On one host the nodes share the clock: they agree to well under a millisecond. Across
// hosts they agree as far as the hosts' clocks do (NTP: a few milliseconds on a LAN), which scales by F
// into simulated time. Nothing is replayed: as with --realtime in one process, the order of messages
// is the network's and the scheduler's, so outcomes match a single-process run's where the scenario
// leaves no close race (each mission completed), not event by event.

#include "cluster/address.hpp"
#include "cluster/node_faults.hpp"
#include "cluster/node_hub.hpp"
#include "cluster/tls.hpp"
#include "runtime/run.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hemuro::cluster {

struct WorldNodeOptions {
  Address listen;                               // port 0: any free port
  std::set<std::string> robots;                 // the robots it hosts itself; the others need nodes
  std::optional<std::set<std::string>> owners;  // the mission owners (agents) it hosts; none given: every one. The
                                                // others need nodes; the world node stands by for them
  std::optional<std::set<std::string>> stations;  // the same, of the charging stations
  double join_timeout = 30.0;                   // [s] wall, for every robot to have a node; and, once no robot is
                                                // left anywhere, for a node to rejoin before the run ends (nodes_lost)
  std::vector<NodeFault> node_faults;
  std::filesystem::path port_file;              // "" none: the port, once listening (written, then renamed); then
                                                // a line `started NS` when the clock starts (its origin, ns since the epoch)
  std::function<void(std::uint16_t port)> on_listening;
  TlsFiles tls;                                 // enabled: mutual TLS, every peer's certificate checked
};

struct WorldNodeResult {
  runtime::RunResult run;
  std::vector<NodeReport> nodes;
};

// Throws std::invalid_argument for bad options (virtual time, unknown robots or node names),
// std::runtime_error when it cannot listen or when robots have no node by the join timeout.
WorldNodeResult run_world_node(const runtime::PreparedRun& run, runtime::RunOptions options,
                               const WorldNodeOptions& node);

// nodes.json.
void write_nodes_json(const std::filesystem::path& file, const std::vector<NodeReport>& nodes);

} // namespace hemuro::cluster
