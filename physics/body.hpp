#pragma once
// What a World needs to know of a robot: how it moves and how big it is. Built
// by the runtime from a robot model file (and its URDF when one is given).

#include "physics/robot_geometry.hpp"

#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

enum class DriveKind {
  unicycle,     // generic robot: turn and drive, no acceleration limits needed
  differential, // Pioneer 3-DX
  skid_steer,   // ROSbot 2.0
  quadrotor     // COEX Clover
};

struct DriveLimits {
  double max_speed = 1.0;          // [m/s] translational (horizontal for a quadrotor)
  double max_accel = 1.0;          // [m/s^2]
  double max_yaw_rate = 1.5;       // [rad/s]
  double arrival_tolerance = 0.1;  // [m] goal reached when closer than this
  double climb_rate = 0.5;         // [m/s] quadrotor vertical speed
  double cruise_altitude = 1.5;    // [m] quadrotor default flight height above the floor
};

struct BodySpec {
  std::string model;                              // robot model name, e.g. "rosbot2"
  DriveKind drive = DriveKind::unicycle;
  DriveLimits limits;
  double radius = 0.25;                           // [m] footprint radius: of the circle planned with when `footprint` is empty; else the polygon's farthest point
  std::vector<Eigen::Vector2d> footprint;         // [m] convex polygon in the pose frame (+X forward) the planner keeps off the geometry, at the heading the robot drives; empty: a circle of `radius`
  double height = 0.3;                            // [m] body height (the slice of the world a UGV must avoid)
  std::shared_ptr<const RobotGeometry> geometry;  // collision shapes; null: a cylinder of radius x height
};

} // namespace hemuro::physics
