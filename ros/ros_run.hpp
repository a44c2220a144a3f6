#pragma once
// A run on the ros backend (`world: {backend: ros}`): its world drives the scenario's robots through
// the middleware (ros/ros_world.hpp), with a model world over the scenario's geometry for path
// estimates (Bullet for an SDF world, kinematic for the empty one), and hemuro's ROS interface
// (ros/mission_interface.hpp) runs beside it. Real time only.

#include "ros/mission_interface.hpp"
#include "ros/ros_world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <memory>

namespace hemuro::ros_bridge {

// Throws MiddlewareUnavailable when no middleware answers.
std::shared_ptr<physics::World> make_ros_run_world(const runtime::PreparedRun& run, RosWorldOptions options = {});

struct RosRunOptions {
  RosWorldOptions world;
  MissionInterfaceOptions interface;
  std::string ns = "hemuro";  // the interface's topics: /<ns>/add_mission ...
};

// Sets `options` up for a run on the ros backend: its world, and a run control (the dashboard's when
// it has one) for the ROS interface, which it returns: keep it until run_scenario has returned.
// Nothing, and null, for other backends. Throws MiddlewareUnavailable, and std::invalid_argument in
// virtual time.
std::unique_ptr<MissionInterface> use_ros_backend(const runtime::PreparedRun& run, runtime::RunOptions& options,
                                                  RosRunOptions ros = {});

} // namespace hemuro::ros_bridge
