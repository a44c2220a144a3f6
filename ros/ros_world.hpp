#pragma once
// The ros backend: a physics::World whose robots are real (or simulated elsewhere) robots behind a
// middleware (ros/middleware.hpp). A navigate command becomes a navigation goal (move_base), a hold
// cancels it; step() runs the middleware's callbacks and reads every robot's pose and battery.
// Paths are estimated, and rays cast, by a model world (kinematic or Bullet) over the same static
// world, which holds the same robots but never moves them.
//
// Failures a command ends with (MotionStatus::failure):
//   "no action server: /R/move_base did not answer within N s"   (nobody serves the robot)
//   "aborted by /R/move_base: ..."  "rejected by /R/move_base: ..."  "lost: /R/move_base went away"
//   "unsupported: ..."  (fly_to, take_off, land: move_base drives ground robots)   "timeout"

#include "physics/world.hpp"
#include "ros/middleware.hpp"

#include <memory>

namespace hemuro::ros_bridge {

struct RosWorldOptions {
  double server_timeout = 10.0; // [s] simulated a navigation goal waits for its action server
};

std::unique_ptr<physics::World> make_ros_world(std::unique_ptr<physics::World> model,
                                               std::unique_ptr<RobotSession> session, RosWorldOptions options = {});

} // namespace hemuro::ros_bridge
