#pragma once
// Moves a quadrotor along straight 3-D legs: horizontal speed at most
// `horizontal_speed`, vertical speed at most `climb_rate`, each leg a straight
// line. Used by both backends; the Bullet backend plans the legs around geometry.

#include "physics/types.hpp"

#include <cstdint>
#include <vector>

namespace hemuro::physics {

class FlightFollower {
public:
  // The legs run from the current position through `waypoints` (world frame [m]).
  void start(const std::vector<Vec3>& waypoints);
  void clear();

  // Advances `position` by dt seconds; true once the last waypoint is reached.
  bool advance(Vec3& position, double horizontal_speed, double climb_rate, double dt);

  bool done() const { return next_ >= waypoints_.size(); }
  const std::vector<Vec3>& waypoints() const { return waypoints_; }
  std::size_t next_waypoint() const { return next_; }
  std::uint64_t starts() const { return starts_; } // flights it was given so far

private:
  std::vector<Vec3> waypoints_;
  std::size_t next_ = 0;
  std::uint64_t starts_ = 0;
};

// Length of the legs from `from` through `waypoints` [m].
double flight_length(const Vec3& from, const std::vector<Vec3>& waypoints);

} // namespace hemuro::physics
