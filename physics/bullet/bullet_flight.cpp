// Quadrotors in the Bullet backend: take-off to an altitude below any ceiling,
// fly_to along legs planned with sweeps of the body (climbing over what is in
// the way, re-checked in flight), landing on the surface found by a ray.

#include "physics/bullet/bullet_convert.hpp"
#include "physics/bullet/bullet_world.hpp"
#include "physics/navigation/motion_accounting.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hemuro::physics::detail {
namespace {

constexpr double kFlightCheckInterval = 0.5; // [s] between sweeps of the leg ahead in flight
constexpr double kFlightCheckRange = 2.0;    // [m] a hit this close ahead replans the flight
constexpr double kLowFlight = 0.2;           // [m] a flight estimate from lower than this starts at cruise altitude

long millimetres(double metres) { return std::lround(metres * 1000.0); }

// The closest hit of a sweep, ignoring the robot's own body.
struct SweepCallback : btCollisionWorld::ClosestConvexResultCallback {
  SweepCallback(const btCollisionObject* self, const btVector3& from, const btVector3& to)
    : ClosestConvexResultCallback(from, to), self(self) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (static_cast<const btCollisionObject*>(proxy->m_clientObject) == self) return false;
    return ClosestConvexResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* self;
};

} // namespace

RobotFlightSpace::RobotFlightSpace(const btCollisionWorld& world, const BulletRobot& robot)
  : world_(world), self_(robot.object.get()), sphere_(btScalar(robot.sweep_radius)), offset_(robot.sweep_offset) {}

double RobotFlightSpace::free_fraction(const Vec3& from, const Vec3& to) const {
  if ((to - from).norm() < 1e-9) return 1.0;
  const Vec3 lift(0, 0, offset_);
  btTransform start = btTransform::getIdentity(), end = btTransform::getIdentity();
  start.setOrigin(to_bt(Vec3(from + lift)));
  end.setOrigin(to_bt(Vec3(to + lift)));
  SweepCallback callback(self_, start.getOrigin(), end.getOrigin());
  callback.m_collisionFilterGroup = kRobotGroup;
  callback.m_collisionFilterMask = kStaticGroup | kRobotGroup;
  world_.convexSweepTest(&sphere_, start, end, callback);
  return callback.hasHit() ? double(callback.m_closestHitFraction) : 1.0;
}

void BulletWorld::start_fly_to(BulletRobot& robot, const Vec2& target) {
  robot.flight_target = target;
  const FlightPlan plan = plan_flight(RobotFlightSpace(collision_, robot), robot.state.pose.position, target);
  if (!plan.ok) return fail(robot, plan.reason);
  robot.flight.start(plan.waypoints);
  robot.next_flight_check = time_ + kFlightCheckInterval;
  robot.activity = Activity::fly;
}

void BulletWorld::start_take_off(BulletRobot& robot, double altitude) {
  const Vec3 here = robot.state.pose.position;
  double target = robot.ground_z + altitude;
  // Stop below a ceiling: a ray up from the top of the body.
  const Vec3 top = here + Vec3(0, 0, robot.shape.top + 1e-3);
  const RayHit hit = ray_test(top, Vec3(here.x(), here.y(), target + robot.shape.top + options_.flight_clearance));
  if (hit.hit) target = std::min(target, hit.point.z() - robot.shape.top - options_.flight_clearance);
  if (target < here.z() - 1e-9 && !robot.state.airborne)
    return fail(robot, fmt::format("unreachable: no headroom to take off at ({:.2f}, {:.2f})", here.x(), here.y()));
  robot.flight.start({Vec3(here.x(), here.y(), std::max(target, here.z()))});
  robot.activity = Activity::fly;
}

void BulletWorld::start_land(BulletRobot& robot) {
  const Vec3 here = robot.state.pose.position;
  const std::optional<double> surface = surface_below(here);
  if (!surface) return fail(robot, fmt::format("unreachable: nothing to land on under ({:.2f}, {:.2f})", here.x(), here.y()));
  robot.landing = true;
  robot.flight.start({Vec3(here.x(), here.y(), *surface)});
  robot.activity = Activity::fly;
}

void BulletWorld::advance_flight(BulletRobot& robot, double h) {
  const DriveLimits& limits = robot.body.limits;
  Vec3& position = robot.state.pose.position;
  if (!robot.landing && now_ >= robot.next_flight_check && !robot.flight.done()) {
    robot.next_flight_check = now_ + kFlightCheckInterval;
    const Vec3& next = robot.flight.waypoints()[robot.flight.next_waypoint()];
    const double leg = (next - position).norm();
    const double free = RobotFlightSpace(collision_, robot).free_fraction(position, next);
    if (free < 1.0 - 1e-6 && free * leg < kFlightCheckRange && std::abs(next.z() - position.z()) < 1e-6) {
      const FlightPlan plan = plan_flight(RobotFlightSpace(collision_, robot), position, robot.flight_target);
      if (!plan.ok) return fail(robot, plan.reason);
      robot.flight.start(plan.waypoints);
    }
  }
  const double speed = limits.max_speed * std::max(robot.command.speed_scale, 0.0);
  const bool arrived = robot.flight.advance(position, speed, limits.climb_rate, h);
  robot.state.airborne = position.z() > robot.ground_z + kAirborneHeight;
  if (!arrived) return;
  if (robot.landing) {
    robot.ground_z = position.z();
    robot.state.airborne = false;
  }
  succeed(robot);
}

PathEstimate BulletWorld::estimate_flight(BulletRobot& robot, const Vec3& from, const Vec3& to) {
  const auto key = std::make_tuple(robot.object->getUserIndex(), millimetres(from.x()), millimetres(from.y()),
                                   millimetres(from.z()), millimetres(to.x()), millimetres(to.y()));
  if (auto found = flight_estimates_.find(key); found != flight_estimates_.end()) return found->second;
  Vec3 start = from;
  const double surface = surface_below(from).value_or(from.z());
  if (from.z() - surface < kLowFlight) start.z() = surface + robot.body.limits.cruise_altitude;
  const FlightPlan plan = plan_flight(RobotFlightSpace(collision_, robot), start, to.head<2>());
  PathEstimate estimate;
  estimate.reachable = plan.ok;
  estimate.length = plan.ok ? plan.length : 0.0;
  estimate.reason = plan.reason;
  flight_estimates_[key] = estimate;
  return estimate;
}

std::optional<double> BulletWorld::surface_below(const Vec3& at) const {
  const RayHit hit = ray_test(at + Vec3(0, 0, 0.05), at - Vec3(0, 0, 1000.0));
  if (!hit.hit) return std::nullopt;
  return hit.point.z();
}

} // namespace hemuro::physics::detail
