#include "physics/navigation/drive_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hemuro::physics {
namespace {

constexpr double kTurnInPlaceError = 0.6; // [rad] differential/skid: beyond it, rotate before driving
constexpr double kCrawlSpeed = 0.05;      // [m/s] least speed while a stop point is still ahead

double accel_of(const DriveLimits& limits) {
  return limits.max_accel > 0.0 ? limits.max_accel : std::numeric_limits<double>::infinity();
}

} // namespace

double wrap_angle(double angle) {
  angle = std::remainder(angle, 2.0 * std::numbers::pi);
  return angle <= -std::numbers::pi ? angle + 2.0 * std::numbers::pi : angle;
}

DriveVelocity drive_towards(DriveKind kind, const DriveLimits& limits, double speed_scale,
                            const Pose& pose, const DriveVelocity& current, const DriveGoal& goal,
                            double dt) {
  const Vec2 to_aim = goal.aim - pose.position.head<2>();
  const double aim_distance = to_aim.norm();
  const double heading_error =
    aim_distance > 1e-9 ? wrap_angle(std::atan2(to_aim.y(), to_aim.x()) - pose.yaw) : 0.0;
  const double max_speed = limits.max_speed * std::max(speed_scale, 0.0);
  const double max_yaw_rate = limits.max_yaw_rate;
  const double stop = std::max(goal.distance_to_stop, 0.0);
  const double no_overshoot = dt > 0.0 ? stop / dt : 0.0;

  if (kind == DriveKind::unicycle) {
    DriveVelocity out;
    out.angular = dt > 0.0 ? std::clamp(heading_error / dt, -max_yaw_rate, max_yaw_rate) : 0.0;
    out.linear = std::min(max_speed * std::max(0.0, std::cos(heading_error)), no_overshoot);
    if (goal.turn_in_place && std::abs(heading_error) > kTurnInPlaceError) out.linear = 0.0;
    // No faster than it can turn onto the arc through the aim point.
    const double curvature = aim_distance > 1e-9 ? std::abs(2.0 * std::sin(heading_error) / aim_distance) : 0.0;
    if (curvature > 1e-9) out.linear = std::min(out.linear, max_yaw_rate / curvature);
    return out;
  }

  const double accel = accel_of(limits);
  double desired_speed = 0.0;
  double curvature = 0.0; // [1/m]
  bool turn_in_place = std::abs(heading_error) > kTurnInPlaceError;
  if (!turn_in_place && aim_distance > 1e-9) {
    curvature = 2.0 * std::sin(heading_error) / aim_distance;
    desired_speed = max_speed * std::cos(heading_error);
    if (std::abs(curvature) > 1e-9) desired_speed = std::min(desired_speed, max_yaw_rate / std::abs(curvature));
    desired_speed = std::min(desired_speed, std::sqrt(2.0 * accel * stop));
    if (stop > 0.0) desired_speed = std::max(desired_speed, std::min(kCrawlSpeed, max_speed));
  }

  DriveVelocity out;
  const double speed_step = accel * dt;
  out.linear = std::clamp(desired_speed, current.linear - speed_step, current.linear + speed_step);
  out.linear = std::clamp(out.linear, 0.0, no_overshoot);
  if (turn_in_place || out.linear <= 1e-9) {
    out.angular = dt > 0.0 ? std::clamp(heading_error / dt, -max_yaw_rate, max_yaw_rate) : 0.0;
  } else {
    out.angular = std::clamp(out.linear * curvature, -max_yaw_rate, max_yaw_rate);
  }
  return out;
}

DriveVelocity brake(DriveKind kind, const DriveLimits& limits, const DriveVelocity& current, double dt) {
  if (kind == DriveKind::unicycle) return {};
  return {std::max(0.0, current.linear - accel_of(limits) * dt), 0.0};
}

void integrate_drive(Pose& pose, const DriveVelocity& velocity, double dt) {
  const double turn = velocity.angular * dt;
  const double travel = velocity.linear * dt;
  if (std::abs(turn) < 1e-9) {
    pose.position.x() += travel * std::cos(pose.yaw);
    pose.position.y() += travel * std::sin(pose.yaw);
  } else {
    const double radius = travel / turn;
    pose.position.x() += radius * (std::sin(pose.yaw + turn) - std::sin(pose.yaw));
    pose.position.y() -= radius * (std::cos(pose.yaw + turn) - std::cos(pose.yaw));
  }
  pose.yaw = wrap_angle(pose.yaw + turn);
}

} // namespace hemuro::physics
