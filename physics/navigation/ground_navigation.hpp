#pragma once
// How a ground robot gets from one point to another, as both backends ask it:
// a map per robot size, the path navigation follows, and its length for the
// bids. The Bullet backend plans on the compiled world's occupancy grids
// (GroundPlanner); the kinematic one drives straight (make_straight_navigation).

#include "physics/navigation/footprint.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/world.hpp"

#include <cstddef>
#include <memory>

namespace hemuro::physics {

class GroundNavigation {
public:
  using MapId = std::size_t;
  virtual ~GroundNavigation() = default;

  // The map of a robot of `footprint` x `height` on a floor at `floor_z` [m].
  virtual MapId map_for(const Footprint& footprint, double height, double floor_z) = 0;
  MapId map_for(double radius, double height, double floor_z) { return map_for(Footprint::circle(radius), height, floor_z); }
  // The path from -> to that navigation follows (world frame [m]).
  virtual GridPath route(MapId map, const Vec2& from, const Vec2& to) = 0;
  // The length of route(), for estimates; may cache.
  virtual PathEstimate estimate(MapId map, const Vec2& from, const Vec2& to) = 0;
};

// Straight lines everywhere: nothing is in the way.
std::unique_ptr<GroundNavigation> make_straight_navigation();

} // namespace hemuro::physics
