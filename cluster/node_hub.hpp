#pragma once
// The world node's hub (protocols/cluster.hpp), the actor published at --listen.
//   receives: JoinNode from nodes' agents; JournalAppend and JournalRead from the journals of the owners
//             on other nodes (under their node's lease); down messages of the agents it welcomed; from the
//             world node's own thread (never from another node): start, end
//   sends:    NodeWelcome (once every robot has a node and the run's actors are up, or a refusal at
//             once); FindRobots to the directory until every welcomed node's robots are listed (at most
//             10 s), then start_deferred_atom to the scenario supervisor and StartOwners to the nodes with
//             owners: the owners start, and their first round calls every robot, as in one process;
//             release_atom to the scenario supervisor when a node with owners is lost (its lease ended
//             first): the world node's standbys of them start from their journals; EndNode at the end;
//             traces of lost nodes' robots and owners (actor_down, and actor_restarted for the owners
//             taken over) and of node faults (fault_injected) to the recorder, lines to the logger
//   ends:     the run (HubShared::end_reason = nodes_lost) when no robot is left, neither on the world
//             node nor on a node, and none rejoined within `rejoin_wait`
//   owns:     the nodes: name, host, pid, robots, owners, lease, state (joining, welcomed, ended, lost),
//             the node faults it was given, and when each node was lost and how long after its fault;
//             the remote owners' journals (in the run's journal store: the world node's output folder)
//   supervised by: the world node (cluster/world_node.hpp); it ends with the run

#include "actors/environment.hpp"
#include "cluster/node_faults.hpp"

#include <caf/actor.hpp>
#include <caf/actor_system.hpp>

#include <atomic>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hemuro::cluster {

struct NodeReport {
  std::string name;
  std::string host;
  std::int32_t pid = 0;
  std::vector<std::string> robots;
  std::vector<std::string> owners;
  std::vector<std::string> stations;
  std::string state;          // joining (never welcomed), welcomed, ended, lost
  double lost_at = -1.0;      // [s] simulated, when its down message came
  std::string lost_reason;
  std::string fault;          // the node fault it was given, as given; "" none
  double fault_at = -1.0;     // [s] simulated, when it was sent
  double detection_s = -1.0;  // wall seconds from the fault's signal to the node's down message
};

// What the hub and the world node's thread share: the thread writes `start` before it sends the
// start message; the hub keeps `missing` current and fulfils the promises.
struct HubShared {
  std::mutex mutex;
  std::optional<actors::Environment> env;   // the run's, set by the thread before start
  caf::actor root;                          // the scenario supervisor: told to start the owners
  std::int64_t origin_unix_ns = 0;
  std::vector<std::string> missing;         // robots without a node yet
  std::vector<std::string> missing_owners;  // owners without a node yet
  std::vector<std::string> missing_stations;  // stations without a node yet
  std::promise<void> all_joined;            // every robot hosted elsewhere has a node
  bool all_joined_set = false;
  std::promise<std::vector<NodeReport>> reports;  // at the end, once every welcomed node ended (or 3 s)
  std::string end_reason;                   // set when the run cannot go on: every robots node gone (nodes_lost)
};

struct HubConfig {
  std::set<std::string> remote_robots;      // the scenario's robots the world node does not host
  std::set<std::string> scenario_robots;    // all of them
  std::set<std::string> remote_owners;      // the scenario's mission owners (agents) the world node leaves to nodes
  std::set<std::string> scenario_owners;    // all of them
  // Each remote owner's standby flag (actors/supervisor.hpp): cleared, with release_atom sent to the
  // scenario supervisor, when the node hosting the owner is lost.
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby;
  std::set<std::string> remote_stations;    // the scenario's charging stations the world node leaves to nodes
  std::set<std::string> scenario_stations;  // all of them
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby_stations;  // as `standby`, of the stations
  std::string digest;                       // cluster/scenario_digest.hpp
  std::vector<NodeFault> faults;
  double rejoin_wait = 30.0;                // [s] wall: with no robot left anywhere, how long to wait for a rejoin
  std::shared_ptr<HubShared> shared;
};

caf::actor spawn_node_hub(caf::actor_system& sys, HubConfig config);

// Messages from the world node's thread.
void start_hub(const caf::actor& hub);                               // env and origin set in shared first
void end_hub(const caf::actor& hub, const std::string& end_reason);  // then wait on shared->reports

} // namespace hemuro::cluster
