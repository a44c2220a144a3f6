#pragma once
// Flight legs for a quadrotor's fly_to: a straight line at the current
// altitude; where a sweep of the body along it hits geometry, climb before the
// first hit to the lowest altitude at which the line is free, fly over, and
// descend back to the cruise altitude after the last hit.

#include "physics/types.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace hemuro::physics {

// What the planner asks of the scene, in the robot's pose coordinates (the
// point on the floor under the body); the implementation knows the body's size.
class FlightSpace {
public:
  virtual ~FlightSpace() = default;
  // Fraction [0, 1] of the straight move from -> to that the body can make before touching anything.
  virtual double free_fraction(const Vec3& from, const Vec3& to) const = 0;
};

struct FlightPlanOptions {
  double climb_step = 0.1;  // [m] altitude search step
  double max_climb = 30.0;  // [m] above the cruise altitude
  double back_off = 0.15;   // [m] climb this far before the first hit, descend this far after the last
};

struct FlightPlan {
  bool ok = false;
  std::vector<Vec3> waypoints; // pose coordinates, world frame [m]; the last is above the target
  double length = 0.0;         // [m] from `from` through the waypoints
  double peak = 0.0;           // [m] highest altitude of the plan (world z)
  std::string reason;          // not ok only
};

FlightPlan plan_flight(const FlightSpace& space, const Vec3& from, const Eigen::Vector2d& to,
                       const FlightPlanOptions& options = {});

} // namespace hemuro::physics
