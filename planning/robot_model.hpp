#pragma once
// A robot model as declared in its model file (models/*.yaml): what it is, how
// it moves, its battery, its atomic tasks and the decomposable tasks it can do.
// Loaded once, shared read-only by every robot of the model.

#include "planning/atomic_task.hpp"
#include "planning/category.hpp"

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::planning {

struct MotionSpec {
  std::string drive = "unicycle";  // unicycle | differential | skid_steer | quadrotor
  double max_speed = 1.0;          // [m/s] controller limit during execution
  double max_accel = 1.0;          // [m/s^2]
  double max_yaw_rate = 1.5;       // [rad/s]
  double arrival_tolerance = 0.1;  // [m]
  double radius = 0.25;            // [m] footprint radius for planning; 0 in a model file without one: from its URDF
  std::vector<std::array<double, 2>> footprint; // [m] footprint polygon (x forward, y left); empty: from `radius` or the URDF
  double height = 0.3;             // [m] body height; 0 in a model file without one: from its URDF
  double climb_rate = 0.5;         // [m/s] quadrotor only
  double cruise_altitude = 1.5;    // [m] quadrotor only
};

// What the battery really spends, which the bid estimates (the atomic tasks'
// costs) need not match: the thesis's ROS battery simulator drained per second
// of motion while the robots estimated per metre.
struct BatterySpec {
  double capacity = 84.0;        // [Wh] informative; costs are in battery %
  double charge_rate = 3.57;     // [%/s] when docked at a spot that can supply it
  double airborne_drain = 0.0;   // [%/s] while airborne (UAV: 100 % / 300 s)
  double drive_drain_per_m = -1.0; // [%/m] driven on the ground; < 0: the model's drive task cost_per_m
  double drive_drain_per_s = 0.0;  // [%/s] while driving on the ground
};

// A decomposable task (thesis Definition 3.4.8): an ordered sequence of atomic
// task names, with repeated groups already unrolled.
struct DecompositionSpec {
  std::string task;                // e.g. "inspectArea"
  std::vector<std::string> steps;  // atomic task names, in order
  bool starts_airborne = false;    // run from the air (emergencyLanding); otherwise from the ground
  bool internal = false;           // the robot runs it of its own accord; never offered as a mission
};

// The tasks a robot runs of its own accord: its charging sequence and its emergency landing always,
// and any a model file marks `internal: true`. No mission may ask for one (the dashboard's and the
// ROS interface's requests are refused).
inline constexpr std::string_view charging_task = "lowBattery";
inline constexpr std::string_view emergency_task = "emergencyLanding";
inline bool is_internal(const DecompositionSpec& spec) {
  return spec.internal || spec.task == charging_task || spec.task == emergency_task;
}

struct RobotModel {
  std::string name;                                  // e.g. "rosbot2"
  std::string source_file;                           // the model file it came from
  Category category = Category::ugv;
  MotionSpec motion;
  BatterySpec battery;
  std::string urdf;                                  // URDF path, resolved against the model file; "" = none
  std::vector<std::string> package_paths;            // folders serving the URDF's package:// URIs, resolved likewise
  std::map<std::string, AtomicTaskSpec> atomic_tasks;    // by name
  std::map<std::string, std::string> urdf_args;      // a xacro URDF's arguments ($(arg name)), by name
  std::map<std::string, DecompositionSpec> tasks;        // decomposable tasks by name

  bool can_do(const std::string& task) const { return tasks.count(task) != 0; }
};

// The estimate's cost per metre of ground motion: cost_per_m of the model's drive task [%/m]; 0 without one.
inline double drive_cost_per_m(const RobotModel& model) {
  for (const auto& [name, spec] : model.atomic_tasks)
    if (spec.action == ActionKind::drive) return spec.cost_per_m;
  return 0.0;
}

} // namespace hemuro::planning
