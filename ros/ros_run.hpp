#pragma once
// A run on the ros backend (`world: {backend: ros}`): its world drives the scenario's robots through
// the middleware (ros/ros_world.hpp), with a model world over the scenario's geometry for path
// estimates (Bullet for an SDF world, kinematic for the empty one). Real time only.

#include "ros/ros_world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <memory>

namespace hemuro::ros_bridge {

// Throws MiddlewareUnavailable when no middleware answers.
std::shared_ptr<physics::World> make_ros_run_world(const runtime::PreparedRun& run, RosWorldOptions options = {});

// Sets `options` up for a run on the ros backend (its world); nothing for other backends.
void use_ros_backend(const runtime::PreparedRun& run, runtime::RunOptions& options, RosWorldOptions ros = {});

} // namespace hemuro::ros_bridge
