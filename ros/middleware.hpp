#pragma once
// What hemuro needs from a robot middleware, and nothing of any one middleware:
// ROS 1 implements it in ros/ros1; a ROS 2 implementation can follow beside it.
//
//   RobotSession   the robots of one run, with the callbacks they share: spin() runs what
//                  arrived since the last call, on the calling thread (the world actor's)
//   RobotLink      one robot: a navigation goal (move_base: /<robot>/move_base), its pose
//                  (odometry: /<robot>/odom), its battery (sensor_msgs/BatteryState: /<robot>/battery)
//   MissionChannel hemuro's own face to the middleware: mission requests in, status out
//
// Frames: poses are in the world frame of the run's StaticWorld (a robot's odometry frame is taken
// for it). Units: metres, radians, seconds, battery %. Nothing here is thread-safe unless it says so.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::ros_bridge {

struct PlanarPose {
  double x = 0.0, y = 0.0, z = 0.0; // [m]
  double yaw = 0.0;                 // [rad]
};

struct PoseReading {
  PlanarPose pose;
  double vx = 0.0, vy = 0.0;        // [m/s] world frame
};

enum class GoalPhase {
  none,      // no goal sent
  pending,   // sent, not yet taken up by the server
  active,    // the server works on it
  succeeded,
  aborted,   // the server gave it up (move_base: no path, stuck...)
  rejected,  // the server refused it
  cancelled, // preempted at our request
  lost       // the server went away while it held the goal
};

struct GoalStatus {
  GoalPhase phase = GoalPhase::none;
  std::string text;  // the server's words, when it gave any
};

class RobotLink {
public:
  virtual ~RobotLink() = default;
  virtual const std::string& action_name() const = 0;   // e.g. /Robo0/move_base
  virtual bool server_connected() const = 0;
  virtual void send_goal(const PlanarPose& goal) = 0;   // replaces any goal in flight
  virtual void cancel_goal() = 0;
  virtual GoalStatus goal() const = 0;
  virtual std::optional<PoseReading> pose() const = 0;  // the latest reading, none before the first
  virtual std::optional<double> battery() const = 0;    // [%] the latest reading
};

class RobotSession {
public:
  virtual ~RobotSession() = default;
  virtual std::unique_ptr<RobotLink> robot(const std::string& name) = 0;
  virtual void spin() = 0;
};

// A request to hemuro, as it came in (the payload is parsed by ros/mission_requests.hpp).
struct MissionRequest {
  enum class Kind { add, cancel };
  Kind kind = Kind::add;
  std::string payload;
};

class MissionChannel {
public:
  virtual ~MissionChannel() = default;
  virtual std::vector<MissionRequest> poll() = 0;     // what arrived since the last call
  virtual void publish_answer(const std::string& json) = 0;
  virtual void publish_missions(const std::string& json) = 0;
  virtual void publish_agents(const std::string& json) = 0;
};

class Middleware {
public:
  virtual ~Middleware() = default;
  virtual std::string describe() const = 0;           // e.g. "ROS 1 at http://127.0.0.1:11311"
  virtual std::unique_ptr<RobotSession> robots() = 0;
  virtual std::unique_ptr<MissionChannel> missions(const std::string& ns) = 0; // topics under /<ns>/
};

class MiddlewareUnavailable : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The process's connection to the middleware hemuro was built with, opened on first use.
// Throws MiddlewareUnavailable saying why: built without ROS, or no master answers.
std::shared_ptr<Middleware> open_middleware();

// Whether hemuro was built with a middleware at all.
bool middleware_built();

} // namespace hemuro::ros_bridge
