#pragma once
// Nodes: one scenario's actors spread over processes and hosts (cluster/). The
// world node hosts the run's clock, recorder, world, services and stations, the
// mission owners it is not told to leave to other nodes, and any robots it is
// given; the other nodes host robot agents, mission owners, or both.
// The actors are the same as in one process and speak the same protocols over
// CAF's BASP: only where they live changes. This is the one conversation that
// exists only between nodes.
//
//   node's agent --JoinNode--> world node's hub (published at --listen HOST:PORT)
//       answered, once every robot and owner of the scenario has a node (or at once when refused), by
//   hub --NodeWelcome--> agent      the run's service handles, clock and journal lease; refused: why
//   hub --StartOwners--> agent      (a node with owners) every node's robots are in the directory: the
//                                   owners start, as the world node's own do
//   hub --EndNode--> agent          the run is over: stop the actors and end the process; answered by
//   agent --NodeCounts--> hub       the messages its actors received, added to the run's summary
//
//   An owner on another node keeps its journal on the world node, through the hub, record by record:
//   owner's journal --JournalAppend{lease, journal, record}--> hub    answered JournalAnswer once the
//                                   record is written through on the world node (and synced when asked)
//   owner's journal --JournalRead{lease, journal}--> hub              answered with every record
//   The lease is the node's, from its welcome; the hub answers only the lease of a welcomed node and only
//   for the journals of the owners it hosts. When the node is lost its lease ends first (fencing: a node
//   that was frozen and continues can write nothing, and an owner acts only on what it journaled), then
//   the world node starts the node's owners itself, and they replay their journals and pick up every
//   open mission where it stood, as an owner restarted in one process does.
//
//   state (hub, per node): joining -> welcomed -> ended   (run over, the node was told)
//                                            \-> lost     (its agent went down: killed, frozen past the
//                                                          connection timeout, or disconnected)
//   A lost node's robots are traced down (history actor_down), so that their missions' owners, which
//   watch them and see them go down too, re-auction what they held; its owners and stations are traced
//   down and restarted on the world node (the owners from their journals; a station afresh, as its
//   supervisor restarts it in one process: the robots it held spots for ask again). Once the run has started, a node may join it only with robots of lost
//   nodes that no node hosts now (a node that comes back, under a new name; owners stay where they were
//   taken over): it is welcomed at once, and its robots are traced restarted and bid again.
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

struct StartOwners {};

using NodeAgent = caf::typed_actor<caf::replies_to<EndNode>::with<NodeCounts>, caf::reacts_to<StartOwners>>;

struct JoinNode {
  std::string node;                 // its name, unique in the run ("node1")
  std::vector<std::string> robots;  // the scenario's robots it hosts, none hosted elsewhere
  std::vector<std::string> owners;  // the scenario's mission owners it hosts (agent names: "CStation1")
  std::vector<std::string> stations;  // the scenario's charging stations it hosts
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
  std::uint64_t journal_lease = 0;  // what its owners' journal records carry (a node without owners: 0)
};

struct JournalAppend {
  std::uint64_t lease = 0;
  std::string journal;              // the owner's journal: "CStation1/owner"
  std::string record;
  bool sync = false;                // wait for the disk, not only for the operating system
};

struct JournalRead {
  std::uint64_t lease = 0;
  std::string journal;
};

struct JournalAnswer {
  std::string refused;              // non-empty: why nothing was written or read (fenced, not its owner, I/O)
  std::vector<std::string> records; // JournalRead: every intact record, in order
  std::uint64_t torn = 0;           // JournalRead: records dropped as torn
  // JournalRead, what was damaged (storage::JournalDamage): five numbers per stretch (after, first, last,
  // offset, bytes) and its reason; the damaged file kept aside on the world node; a header no restart reads.
  std::vector<std::uint64_t> damage;
  std::vector<std::string> damage_what;
  std::string kept_aside;
  bool unreadable = false;
};

using NodeHub = caf::typed_actor<caf::replies_to<JoinNode>::with<NodeWelcome>,
                                 caf::replies_to<JournalAppend>::with<JournalAnswer>,
                                 caf::replies_to<JournalRead>::with<JournalAnswer>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, EndNode& x) {
  return f(caf::meta::type_name("EndNode"), x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, NodeCounts& x) {
  return f(caf::meta::type_name("NodeCounts"), x.received);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StartOwners&) {
  return f(caf::meta::type_name("StartOwners"));
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, JoinNode& x) {
  return f(caf::meta::type_name("JoinNode"), x.node, x.robots, x.owners, x.stations, x.scenario, x.host, x.pid,
           x.agent);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, NodeWelcome& x) {
  return f(caf::meta::type_name("NodeWelcome"), x.refused, x.recorder, x.directory, x.logger, x.world,
           x.origin_unix_ns, x.time_scale, x.seed, x.log_level, x.trace_level, x.trace_samples, x.journal_lease);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, JournalAppend& x) {
  return f(caf::meta::type_name("JournalAppend"), x.lease, x.journal, x.record, x.sync);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, JournalRead& x) {
  return f(caf::meta::type_name("JournalRead"), x.lease, x.journal);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, JournalAnswer& x) {
  return f(caf::meta::type_name("JournalAnswer"), x.refused, x.records, x.torn, x.damage, x.damage_what, x.kept_aside,
           x.unreadable);
}

} // namespace hemuro::proto
