#include "physics/navigation/flight_planner.hpp"

#include "physics/navigation/flight_follower.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hemuro::physics {
namespace {

constexpr double kFree = 1.0 - 1e-6;

Vec3 at_altitude(const Vec3& p, double z) { return Vec3(p.x(), p.y(), z); }

} // namespace

FlightPlan plan_flight(const FlightSpace& space, const Vec3& from, const Eigen::Vector2d& to,
                       const FlightPlanOptions& options) {
  FlightPlan plan;
  const double cruise = from.z();
  const Vec3 goal(to.x(), to.y(), cruise);
  const Vec3 line = goal - from;
  const double length = line.head<2>().norm();
  plan.peak = cruise;
  auto finish = [&] {
    plan.ok = true;
    plan.length = flight_length(from, plan.waypoints);
    for (const Vec3& w : plan.waypoints) plan.peak = std::max(plan.peak, w.z());
    return plan;
  };
  if (length < 1e-9 || space.free_fraction(from, goal) >= kFree) {
    plan.waypoints = {goal};
    return finish();
  }

  // The lowest altitude, above the cruise, at which the whole line is free.
  const double headroom = space.free_fraction(from, at_altitude(from, cruise + options.max_climb)) * options.max_climb;
  double over = cruise;
  bool found = false;
  for (double climb = options.climb_step; climb <= headroom + 1e-9; climb += options.climb_step) {
    over = cruise + climb;
    if (space.free_fraction(at_altitude(from, over), at_altitude(goal, over)) >= kFree) {
      found = true;
      break;
    }
  }
  if (!found) {
    plan.reason = fmt::format("unreachable: no free altitude over the geometry between ({:.2f}, {:.2f}) and "
                              "({:.2f}, {:.2f}) below {:.2f} m",
                              from.x(), from.y(), to.x(), to.y(), cruise + headroom);
    return plan;
  }

  const Vec3 direction = line / length;
  const double first_hit = space.free_fraction(from, goal) * length;
  const double last_hit = (1.0 - space.free_fraction(goal, from)) * length;
  const double climb_at = std::max(0.0, first_hit - options.back_off);
  const double descend_at = std::min(length, last_hit + options.back_off);

  Vec3 climb_low = from + direction * climb_at;
  if (climb_at > 0.0 && space.free_fraction(climb_low, at_altitude(climb_low, over)) < kFree) climb_low = from;
  if (space.free_fraction(climb_low, at_altitude(climb_low, over)) < kFree) {
    plan.reason = fmt::format("unreachable: cannot climb to {:.2f} m at ({:.2f}, {:.2f})", over, climb_low.x(),
                              climb_low.y());
    return plan;
  }
  Vec3 descend_low = from + direction * descend_at;
  descend_low.z() = cruise;
  bool descend = space.free_fraction(at_altitude(descend_low, over), descend_low) >= kFree;
  if (!descend && descend_at < length) {
    descend_low = goal;
    descend = space.free_fraction(at_altitude(goal, over), goal) >= kFree;
  }

  if (climb_at > 0.0 && climb_low != from) plan.waypoints.push_back(climb_low);
  plan.waypoints.push_back(at_altitude(climb_low, over));
  if (!descend) {
    plan.waypoints.push_back(at_altitude(goal, over)); // the target is under geometry: stay above it
    return finish();
  }
  plan.waypoints.push_back(at_altitude(descend_low, over));
  plan.waypoints.push_back(descend_low);
  if ((descend_low - goal).head<2>().norm() > 1e-9) plan.waypoints.push_back(goal);
  return finish();
}

} // namespace hemuro::physics
