#pragma once
// Nodes: one scenario's actors spread over processes and hosts (cluster/). The
// world node hosts the run's clock, recorder, world, services, stations and
// mission owners (and any robots it is given); robots nodes host robot agents.
// The actors are the same as in one process and speak the same protocols over
// CAF's BASP: only where they live changes. This is the one conversation that
// exists only between nodes.
//
//   robots node's agent --JoinNode--> world node's hub (published at --listen HOST:PORT)
//       answered, once every robot of the scenario has a node (or at once when it is refused), by
//   hub --NodeWelcome--> agent      the run's service handles and clock; refused: why, nothing else
//   hub --EndNode--> agent          the run is over: stop the robots and end the process; answered by
//   agent --NodeCounts--> hub       the messages its actors received, added to the run's summary
//
//   state (hub, per node): joining -> welcomed -> ended   (run over, the node was told)
//                                            \-> lost     (its agent went down: killed, frozen past the
//                                                          connection timeout, or disconnected)
//   A lost node's robots are traced down (history actor_down), so that their missions' owners, which
//   watch them and see them go down too, re-auction what they held. Once the run has started, a node may
//   join it only with robots of lost nodes that no node hosts now (a node that comes back, under a new
//   name): it is welcomed at once, and its robots are traced restarted (actor_restarted) and bid again.
//
//   The agent watches the hub: when the world node goes (killed, frozen, gone) the robots node ends
//   with exit code 4 (cluster/robots_node.hpp).
//
// Bounds: a join is answered within the world node's join timeout (default 30 s); heartbeats every
// 250 ms and a connection timeout of 1.5 s (cluster/middleman.hpp) bound how long a dead or frozen
// peer goes unnoticed. Every field is checked by the hub before anything is done with it.

#include "protocols/directory.hpp"
#include "protocols/logging.hpp"
#include "protocols/trace.hpp"
#include "protocols/world.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hemuro::proto {

struct EndNode {
  std::string reason;  // the run's end reason (all_missions_done, max_time, ...)
};

// What a node's actors received, by kind of actor (actors::ActorKind's order), for the run's summary.
struct NodeCounts {
  std::vector<std::uint64_t> received;  // at most one entry per kind; more are ignored
};

using NodeAgent = caf::typed_actor<caf::replies_to<EndNode>::with<NodeCounts>>;

struct JoinNode {
  std::string node;                 // its name, unique in the run ("node1")
  std::vector<std::string> robots;  // the scenario's robots it hosts, none hosted elsewhere
  std::string scenario;             // the digest of the scenario as it loaded it (cluster/scenario_digest.hpp)
  std::string host;                 // its host name
  std::int32_t pid = 0;             // its process id (node faults reach nodes on the world node's host only)
  NodeAgent agent;                  // whom the hub watches and tells the run is over
};

struct NodeWelcome {
  std::string refused;              // non-empty: why the node may not join; nothing else is set
  Recorder recorder;
  Directory directory;              // the services' fronts: stable across restarts
  Logger logger;
  WorldService world;
  std::int64_t origin_unix_ns = 0;  // simulated time 0 on the system clock [ns since the epoch]
  double time_scale = 1.0;          // simulated seconds per wall second
  std::uint64_t seed = 1;           // every actor's random stream derives from it
  std::uint8_t log_level = 1;       // actors::LogLevel
  std::uint8_t trace_level = 0;     // actors::TraceLevel
  bool trace_samples = true;
};

using NodeHub = caf::typed_actor<caf::replies_to<JoinNode>::with<NodeWelcome>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, EndNode& x) {
  return f(caf::meta::type_name("EndNode"), x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, NodeCounts& x) {
  return f(caf::meta::type_name("NodeCounts"), x.received);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, JoinNode& x) {
  return f(caf::meta::type_name("JoinNode"), x.node, x.robots, x.scenario, x.host, x.pid, x.agent);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, NodeWelcome& x) {
  return f(caf::meta::type_name("NodeWelcome"), x.refused, x.recorder, x.directory, x.logger, x.world,
           x.origin_unix_ns, x.time_scale, x.seed, x.log_level, x.trace_level, x.trace_samples);
}

} // namespace hemuro::proto
