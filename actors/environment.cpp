#include "actors/environment.hpp"

#include <atomic>

namespace hemuro::actors {

std::string_view to_string(ActorKind kind) {
  static constexpr std::array<std::string_view, actor_kind_count> names{
    "agent", "bidder", "executor", "battery", "reporter", "owner", "station", "spot", "directory", "logger", "world",
    "supervisor", "recorder"};
  return names[static_cast<std::size_t>(kind)];
}

std::uint64_t MessageCounters::total() const {
  std::uint64_t sum = 0;
  for (std::size_t k = 0; k < actor_kind_count; ++k)
    if (static_cast<ActorKind>(k) != ActorKind::recorder) sum += received[k].load(std::memory_order_relaxed);
  return sum;
}

} // namespace hemuro::actors

#include "actors/actor_base.hpp"

namespace hemuro::actors {

namespace {
std::atomic<std::size_t> live_actor_count{0};
}

std::size_t live_actors() { return live_actor_count.load(); }
void detail::count_actor(int change) { live_actor_count.fetch_add(static_cast<std::size_t>(change)); }

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name, ActorKind kind, std::uint64_t stream) {
  // FNV-1a over the name and kind, mixed with the run seed (splitmix64 finaliser).
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  h = (h ^ static_cast<std::uint64_t>(kind)) * 1099511628211ull;
  if (stream) h = (h ^ stream) * 1099511628211ull;
  std::uint64_t z = h + run_seed * 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

bool traced(TraceLevel level, history::Kind kind) {
  if (level == TraceLevel::everything) return true;
  using K = history::Kind;
  switch (kind) {
    case K::execution_step:
    case K::robot_status:
    case K::robot_sample:
    case K::robot_path:
    case K::step_opened:
    case K::step_closed: return false;
    default: return true;
  }
}

} // namespace hemuro::actors
