#pragma once
// A robot's battery as the world holds it: the physical truth that survives
// any restart of the robot's software. It drains by the model's battery spec
// (per metre and per second driven, per second airborne, independently of the
// bids' estimates), by the fixed cost of each step, and is refilled at a spot.

#include "planning/robot_model.hpp"

namespace hemuro::planning {

// Odometry since the robot appeared: what the pack drains by.
struct Odometry {
  double driving_distance = 0.0;  // [m] on the ground
  double driving_time = 0.0;      // [s] moving on the ground
  double airborne_time = 0.0;     // [s]
};

class BatteryPack {
public:
  BatteryPack(const RobotModel& model, double level);

  double level() const { return level_; }  // [%] in [0, 100]

  // Drains by what the odometry advanced since the last call; returns the drain [%].
  double follow(const Odometry& odometry);
  // Fixed costs, sudden losses (positive: drain) [%]; returns what was really taken.
  double drain(double amount);
  // Charge delivered [%]; returns what fitted.
  double charge(double amount);

private:
  BatterySpec spec_;
  double level_;
  Odometry last_;
};

} // namespace hemuro::planning
