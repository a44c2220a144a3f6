#pragma once
// What every actor of a run is given at spawn: the run's clock conventions,
// counters and storage (process-local), and the handles of the shared services.

#include "protocols/directory.hpp"
#include "protocols/logging.hpp"
#include "protocols/trace.hpp"
#include "protocols/world.hpp"

#include <caf/actor_clock.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string_view>

namespace hemuro::storage {
class JournalStore;
}

namespace hemuro::actors {

enum class ActorKind : std::uint8_t {
  agent, bidder, executor, battery, reporter, owner, station, spot, directory, logger, world, supervisor, recorder
};
inline constexpr std::size_t actor_kind_count = 13;
std::string_view to_string(ActorKind kind);

// Messages received per kind of actor, counted at enqueue (a timer an actor
// sets for itself is not counted), and what the link faults did to messages.
struct MessageCounters {
  std::array<std::atomic<std::uint64_t>, actor_kind_count> received{};
  std::atomic<std::uint64_t> dropped{0};
  std::atomic<std::uint64_t> delayed{0};
  std::atomic<std::uint64_t> duplicated{0};
  std::atomic<std::uint64_t> reordered{0};
  std::uint64_t total() const;  // without the recorder's: instrumentation is not traffic
};

// Seeded faults on the messages between agents (owners, robots, stations, spots).
struct LinkFaults {
  double drop = 0.0;       // probability a message is lost
  double delay = 0.0;      // [s] every message is delayed uniformly in [0, delay]
  double duplicate = 0.0;  // probability a message arrives twice
  double reorder = 0.0;    // probability a message is held back by up to a second more, behind later ones
  bool any() const { return drop > 0 || delay > 0 || duplicate > 0 || reorder > 0; }
};

// Deliberate bugs, for the tests that show the invariant checker catches them.
// Never set outside tests.
struct Sabotage {
  bool owner_forgets_missions = false;  // a restarted owner leaves its journal's open missions out
  bool robot_completes_twice = false;   // a robot runs each mission it completed once more
  bool spot_never_frees = false;        // a spot keeps its reservation after charging
  bool robot_gives_up_silently = false; // a robot's lapsed reservation is not reported to its owner
  bool owner_cancels_repeated_confirm = false;  // an owner cancels a mission whose Confirm came twice
  bool uav_stays_airborne = false;      // a UAV with nothing to fly hovers instead of landing
  bool uav_ignores_reach = false;       // a UAV flies to a charging spot out of its reach
};

// How much of the event log is written: below the level, lines are not even made.
enum class LogLevel : std::uint8_t { debug, info, off };

// What the history keeps: everything, or (at scale) the missions' lifecycle, executions, charging,
// supervision and faults, without robot statuses, samples, steps and the owners' bounded waits.
enum class TraceLevel : std::uint8_t { everything, missions };
bool traced(TraceLevel level, history::Kind kind);

struct RunContext {
  double time_scale = 1.0;                  // simulated seconds per second of the actor clock
  caf::actor_clock::time_point origin{};    // actor-clock reading at simulated time 0
  std::uint64_t seed = 1;                   // every actor's random stream derives from it
  std::shared_ptr<MessageCounters> counters = std::make_shared<MessageCounters>();
  std::shared_ptr<storage::JournalStore> journals;  // durable actors' journals; null: none are kept
  LinkFaults link_faults;
  bool trace_samples = true;                // robot samples in the history (positions, batteries)
  TraceLevel trace_level = TraceLevel::everything;
  LogLevel log_level = LogLevel::info;      // `say` lines are info, bids and other chatter debug
  Sabotage sabotage;
};

struct Services {
  proto::Logger logger;
  proto::Directory directory;
  proto::WorldService world;
  proto::Recorder recorder;
};

struct Environment {
  std::shared_ptr<const RunContext> run;
  Services services;
};

} // namespace hemuro::actors
