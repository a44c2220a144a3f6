#pragma once
// Robot-robot avoidance on the ground: where a robot must stop for another,
// who gives way, and the last-resort guard that never lets footprints overlap.
//
// Every ground robot has a trail: its position, and when it drives (has a path
// and is not waiting) the next metres of its path. A robot must stop before the
// point of its own trail where its footprint would come within `safety` of
// another's trail. Of two driving robots whose trails conflict, the one farther
// from the conflict gives way (on a tie, the higher index); the other drives
// on. A waiting or parked robot is just an obstacle in the way, which the
// world replans around, or moves out of the way when it is parked (see BulletWorld).

#include "physics/navigation/path_follower.hpp"

#include <array>
#include <limits>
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

// The robot that moving `self` to `next` would bring closer than the sum of
// radii plus `guard` while getting nearer to it, or kNoRobot when the move is free.
std::size_t move_blocker(const std::vector<TrafficAgent>& agents, std::size_t self, const Vec2& next, double guard);

} // namespace hemuro::physics
