#pragma once
// What every actor of a run is given at spawn: the run's clock conventions
// and counters (process-local) and the handles of the shared services.

#include "protocols/directory.hpp"
#include "protocols/logging.hpp"
#include "protocols/world.hpp"

#include <caf/actor_clock.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string_view>

namespace hemuro::actors {

enum class ActorKind : std::uint8_t {
  agent, bidder, executor, battery, reporter, owner, station, spot, directory, logger, world, supervisor
};
inline constexpr std::size_t actor_kind_count = 12;
std::string_view to_string(ActorKind kind);

// Messages received per kind of actor, counted at enqueue (a timer an actor
// sets for itself is not counted).
struct MessageCounters {
  std::array<std::atomic<std::uint64_t>, actor_kind_count> received{};
  std::uint64_t total() const;
};

struct RunContext {
  double time_scale = 1.0;                  // simulated seconds per second of the actor clock
  caf::actor_clock::time_point origin{};    // actor-clock reading at simulated time 0
  std::uint64_t seed = 1;                   // every actor's random stream derives from it
  std::shared_ptr<MessageCounters> counters = std::make_shared<MessageCounters>();
};

struct Services {
  proto::Logger logger;
  proto::Directory directory;
  proto::WorldService world;
};

struct Environment {
  std::shared_ptr<const RunContext> run;
  Services services;
};

} // namespace hemuro::actors
