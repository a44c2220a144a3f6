#pragma once
// Robot-robot avoidance on the ground: where a robot must stop for another,
// who gives way, cycles of waits, and the last-resort guard that never lets
// footprints overlap.
//
// Every ground robot has a trail: its position, and when it drives (has a path
// and is not waiting) the next metres of its path. A robot must stop before the
// point of its own trail where its footprint would come within `safety` of
// another's trail. Of two driving robots whose trails conflict, the one farther
// from the conflict gives way (on a tie, the higher index); the other drives
// on. A waiting or parked robot is just an obstacle in the way, which the
// world replans around, or moves out of the way when it is parked (see BulletWorld).

#include "physics/navigation/path_follower.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace hemuro::physics {

constexpr std::size_t kTrailCapacity = 8;
constexpr std::size_t kNoRobot = std::numeric_limits<std::size_t>::max();

struct TrafficAgent {
  Vec2 position = Vec2::Zero(); // world frame [m]
  double radius = 0.0;          // footprint [m]
  bool on_ground = true;        // airborne robots take no part
  bool has_path = false;        // follows a path (possibly waiting)
  bool driving = false;         // has a path and is not waiting: others must keep off its trail
  std::array<Vec2, kTrailCapacity> trail{}; // trail[0] = position, then the path ahead
  std::size_t trail_size = 1;
};

// Fills agent.trail from its position along `path` for `length` metres.
void set_trail(TrafficAgent& agent, const PathFollower& path, double length);

// Arc length [m] along me's trail at which me's footprint first comes within
// `safety` of other's footprint anywhere on other's trail (its position only,
// unless `other_trail`); +inf when it does not. Positions already that close
// only count when the trail gets nearer still, so robots can move apart.
double conflict_arc(const TrafficAgent& me, const TrafficAgent& other, bool other_trail, double safety);

// Whether `me` gives way to `other` when both drive and their trails conflict.
bool gives_way(std::size_t me, std::size_t other, double my_arc, double other_arc);

// Waits between robots: `blocker(i)` is the robot i waits for, or kNoRobot; `count` robots in all.
// A robot never gives way to one that waits, directly or through others, for it (that would close a
// cycle of waits, which waiting cannot end); a cycle that forms anyway (a robot standing in another's
// way) is ended by one of its robots stepping aside: of two, as the caller decides; of more, the
// highest index (cycle_victim).
template <typename Blocker>
bool waits_for(Blocker&& blocker, std::size_t count, std::size_t from, std::size_t target) {
  std::size_t at = from;
  for (std::size_t hops = 0; hops <= count; ++hops) {
    at = blocker(at);
    if (at == kNoRobot) return false;
    if (at == target) return true;
  }
  return false;
}
// The robots of the cycle of waits through `index` (it first), or none when its waits lead elsewhere.
template <typename Blocker>
std::vector<std::size_t> wait_cycle(Blocker&& blocker, std::size_t count, std::size_t index) {
  std::vector<std::size_t> cycle{index};
  for (std::size_t at = blocker(index); at != kNoRobot && cycle.size() <= count; at = blocker(at)) {
    if (at == index) return cycle;
    for (std::size_t member : cycle)
      if (member == at) return {}; // a cycle further on, which does not pass `index`
    cycle.push_back(at);
  }
  return {};
}
// Of a cycle of three or more, the robot that steps aside.
std::size_t cycle_victim(const std::vector<std::size_t>& cycle);

// Where an agent's trail and footprint lie: the box of its trail grown by its radius.
Eigen::AlignedBox2d trail_box(const TrafficAgent& agent);

// The agents by where their trails lie, in square cells, so that traffic compares a robot with its
// neighbours only. Kept up to date agent by agent (update() after an agent's trail changed).
class TrafficIndex {
public:
  explicit TrafficIndex(double cell = 2.0) : cell_(cell) {}
  void update(std::size_t index, const TrafficAgent& agent);
  // The agents whose trail box meets `box`, ascending (so that ties fall as a scan of every agent would).
  void near(const Eigen::AlignedBox2d& box, std::vector<std::size_t>& out) const;

private:
  std::int64_t key(long x, long y) const { return (static_cast<std::int64_t>(x) << 32) ^ (y & 0xffffffffL); }
  struct Entry {
    Eigen::AlignedBox2d box;
    long x0 = 0, y0 = 0, x1 = -1, y1 = -1; // the cells it is in
  };
  double cell_;
  std::vector<Entry> entries_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
  mutable std::vector<std::uint32_t> seen_; // by agent: the query that last listed it
  mutable std::uint32_t query_ = 0;
};

// The robot that moving `self` to `next` would bring closer than the sum of
// radii plus `guard` while getting nearer to it, or kNoRobot when the move is free.
// With an index, only its neighbours are looked at (`scratch` holds them).
std::size_t move_blocker(const std::vector<TrafficAgent>& agents, std::size_t self, const Vec2& next, double guard);
std::size_t move_blocker(const std::vector<TrafficAgent>& agents, const TrafficIndex& index, std::size_t self,
                         const Vec2& next, double guard, std::vector<std::size_t>& scratch);

} // namespace hemuro::physics
