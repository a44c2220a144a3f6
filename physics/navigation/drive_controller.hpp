#pragma once
// Velocity commands for a ground robot steering towards a point, and their
// integration. Stateless: the caller keeps the pose and the last velocity.
//
//   unicycle              : turn at up to max_yaw_rate, drive at max_speed * cos(heading error)
//                           (in place beyond 90 degrees) and no faster than the arc to the
//                           aim point allows at max_yaw_rate; speed changes instantly.
//   differential, skid    : pure pursuit on the look-ahead point, speed limited by the
//                           curvature (max_yaw_rate), by max_accel and by the distance left
//                           before a stop; turns in place when the heading error is large.

#include "physics/body.hpp"

#include <Eigen/Core>

namespace hemuro::physics {

using Vec2 = Eigen::Vector2d;

struct DriveVelocity {
  double linear = 0.0;  // [m/s] along the heading
  double angular = 0.0; // [rad/s] about +Z
};

struct DriveGoal {
  Vec2 aim = Vec2::Zero();       // look-ahead point to steer towards, world frame [m]
  double distance_to_stop = 0.0; // [m] path length left before the robot must be at rest
  bool turn_in_place = false;    // unicycle too turns in place beyond the differential drive's heading error
};

// The velocity for the next dt seconds. `current` is the velocity of the previous step.
DriveVelocity drive_towards(DriveKind kind, const DriveLimits& limits, double speed_scale,
                            const Pose& pose, const DriveVelocity& current, const DriveGoal& goal,
                            double dt);

// Velocity that brings the robot to rest as fast as its limits allow.
DriveVelocity brake(DriveKind kind, const DriveLimits& limits, const DriveVelocity& current, double dt);

// Moves `pose` along the arc of constant (linear, angular) velocity for dt seconds.
void integrate_drive(Pose& pose, const DriveVelocity& velocity, double dt);

// Angle wrapped to (-pi, pi] [rad].
double wrap_angle(double angle);

} // namespace hemuro::physics
