#pragma once
// A robots node: robot agents of a scenario, and any of its mission owners, in a process of their own,
// in a run that the world node drives (protocols/cluster.hpp).
//
//   1. connect to the world node's hub at --join (retrying until `connect_timeout`: the world node may
//      start later), and send JoinNode with its robots and the scenario's digest; when the link breaks
//      before the welcome, connect and join again (until the same deadline)
//   2. on the welcome: anchor its clock to the run's origin, and start its robots under a fleet
//      supervisor (actors/scenario_tree.hpp), handed the run's recorder, directory, logger and world:
//      the same agents and modules as in one process, talking to the same services over BASP; its owners
//      start under an owner supervisor when the hub says so (StartOwners), journaling on the world node
//      under the node's lease (cluster/remote_journal.hpp)
//   3. run until the hub says the run is over (exit 0), or until the world node is gone (exit 4: killed,
//      frozen past the connection timeout, or its host unreachable), or its fleet gives up (exit 1), or
//      it is told to stop (SIGTERM, Ctrl-C: exit 130, its robots ended as at the run's end)
//
// Its robots' own journals are kept in its memory: a robot agent restarted by the node's fleet
// supervisor reads them back; when the node dies they die with it, and the missions its robots held
// are re-auctioned by their owners (whose journals are on the world node). Its owners' journals are the
// world node's: when the node is lost, the world node starts them itself and they replay them.

#include "cluster/address.hpp"
#include "cluster/tls.hpp"
#include "runtime/prepared_run.hpp"

#include <string>
#include <vector>

namespace hemuro::cluster {

struct RobotsNodeOptions {
  Address join;
  std::string name;                // unique in the run
  std::vector<std::string> robots; // the scenario's robots it hosts
  std::vector<std::string> owners; // the scenario's mission owners it hosts (agent names)
  std::vector<std::string> stations; // the scenario's charging stations it hosts
  double connect_timeout = 30.0;   // [s] wall
  TlsFiles tls;                    // enabled: mutual TLS (the world node's must be too)
};

struct RobotsNodeEnd {
  int exit_code = 0;     // 0 the run ended; 1 refused or an error; 4 the world node is gone
  std::string message;   // why, for the operator ("" when the run ended)
};

inline constexpr int exit_world_lost = 4;
inline constexpr int exit_interrupted = 130;  // SIGTERM or Ctrl-C (runtime/interrupt.hpp): it ended its robots

// Throws std::invalid_argument for robots that are not the scenario's, owners that own none of its
// missions, or a node that hosts neither.
RobotsNodeEnd run_robots_node(const runtime::PreparedRun& run, const RobotsNodeOptions& options);

} // namespace hemuro::cluster
