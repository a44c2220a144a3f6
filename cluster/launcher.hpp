#pragma once
// `hemuro run SCENARIO --nodes N` on one host: the world node and N - 1 robots nodes as child
// processes of this one (fork and exec of the same binary), on loopback, each known by its pid and
// ended by its pid, never by name.
//
//   1. start the world node (`node --listen 127.0.0.1:0 --port-file F`) and wait for its port
//   2. start the robots nodes (`node --join 127.0.0.1:PORT --name nodeK --robots ...`), and the owners
//      and stations nodes when the plan has them (`--name owners --owners ...`, `--name stations
//      --stations ...`; the world node is told `--owners none`, `--stations none`)
//   3. wait for the world node's exit: its exit code is the run's; it writes the outputs and prints
//      the summary (the children share this process's terminal)
//   4. give the robots nodes 5 s to end by themselves (the world node tells them), then continue any
//      that is stopped and end the rest (SIGTERM, then SIGKILL), each by its pid, and reap them all
// Children are told to stop when the launcher dies (PR_SET_PDEATHSIG: SIGTERM, which every node handles:
// the world node ends its run as interrupted and writes its outputs, which `hemuro run --resume`
// continues; a robots node ends its robots), and when the launcher is (SIGINT, SIGTERM: the world node
// first, whose end tells the others), or past the plan's wall limit.
//
// Each robots node joins through its own link of a relay in this process (cluster/relay.hpp), which
// makes the cuts (`cut NODE at T [for D]`, network partitions) on the world node's clock: T / F wall
// seconds after the origin the world node writes to the port file (one host, one system clock). The
// launcher, not the world node's hub, makes them because the relay is here; the hub is given them
// too and traces and times them. When a cut heals while the run goes on and its node has ended
// because it saw the world node gone (exit 4), the launcher starts a node with the same robots under
// a new name (node1b for node1): the lost node's rejoin (retried while the hub refuses it, as it does
// until it has seen the node lost too).

#include "cluster/node_faults.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::cluster {

struct LocalRunPlan {
  std::filesystem::path program;                        // this binary
  std::string scenario;
  std::vector<std::string> common;                      // given to every node (--set ...)
  std::vector<std::string> world;                       // the world node's own (--out, --realtime, ...)
  std::vector<std::vector<std::string>> robots;         // the robots of each robots node
  std::vector<std::string> owners;                      // non-empty: a node of its own hosts these mission owners
  std::vector<std::string> stations;                    // non-empty: a node of its own hosts these charging stations
  std::filesystem::path port_file;                      // where the world node writes its port
  double start_timeout = 30.0;                          // [s] for the world node to listen
  bool quiet = false;                                   // the children's standard output to /dev/null (stderr kept)
  std::vector<NodeFault> cuts;                          // made by the relay; give them to the world node too
  double time_scale = 1.0;                              // the world node's --realtime factor (for the cuts' times)
  double wall_limit = 0.0;                              // [s] > 0: past it the world node is told to stop (SIGTERM:
                                                        // it ends as interrupted, with its outputs), then killed
};

// What became of a cut's node.
struct CutReport {
  NodeFault cut;
  bool made = false;          // the run lasted until the cut
  bool healed = false;
  double node_ended_s = -1;   // wall seconds from the cut to its node's exit; -1 when it did not end then
  int node_exit = -1;         // that exit's code (4: it saw the world node gone)
  std::string rejoined;       // the node started with its robots after the heal, once welcomed or still running
};

struct LocalRunEnd {
  int exit_code = 0;    // the world node's; 4 when it died by a signal; 1 when it could not start; 130 interrupted
  std::string message;  // "" when the world node ended by itself
  std::vector<CutReport> cuts;
};

LocalRunEnd run_local_nodes(const LocalRunPlan& plan);

// The names the launcher gives its robots nodes: node1, node2, ...; node1b when node1's robots rejoin.
std::string robots_node_name(std::size_t index);
// And its owners node and stations node.
inline constexpr std::string_view owners_node_name = "owners";
inline constexpr std::string_view stations_node_name = "stations";

} // namespace hemuro::cluster
