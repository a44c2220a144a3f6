#include "physics/navigation/flight_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hemuro::physics {

void FlightFollower::start(const std::vector<Vec3>& waypoints) {
  ++starts_;
  waypoints_.assign(waypoints.begin(), waypoints.end());
  next_ = 0;
}

void FlightFollower::clear() {
  waypoints_.clear();
  next_ = 0;
}

bool FlightFollower::advance(Vec3& position, double horizontal_speed, double climb_rate, double dt) {
  double time_left = dt;
  while (next_ < waypoints_.size() && time_left > 0.0) {
    const Vec3 leg = waypoints_[next_] - position;
    const double horizontal = leg.head<2>().norm();
    const double vertical = std::abs(leg.z());
    const double inf = std::numeric_limits<double>::infinity();
    const double horizontal_time = horizontal > 1e-12 ? (horizontal_speed > 0.0 ? horizontal / horizontal_speed : inf) : 0.0;
    const double vertical_time = vertical > 1e-12 ? (climb_rate > 0.0 ? vertical / climb_rate : inf) : 0.0;
    const double leg_time = std::max(horizontal_time, vertical_time);
    if (leg_time <= time_left + 1e-9) { // within rounding of the step: arrive now
      position = waypoints_[next_];
      ++next_;
      time_left = std::max(0.0, time_left - leg_time);
    } else {
      if (!std::isfinite(leg_time)) return false;
      position += leg * (time_left / leg_time);
      time_left = 0.0;
    }
  }
  return done();
}

double flight_length(const Vec3& from, const std::vector<Vec3>& waypoints) {
  double length = 0.0;
  Vec3 at = from;
  for (const Vec3& next : waypoints) {
    length += (next - at).norm();
    at = next;
  }
  return length;
}

} // namespace hemuro::physics
