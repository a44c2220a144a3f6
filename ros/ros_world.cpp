#include "ros/ros_world.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace hemuro::ros_bridge {

namespace {

using physics::MotionKind;
using physics::MotionPhase;

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

const char* kind_name(MotionKind k) {
  switch (k) {
    case MotionKind::navigate: return "navigate";
    case MotionKind::fly_to: return "fly_to";
    case MotionKind::take_off: return "take_off";
    case MotionKind::land: return "land";
    case MotionKind::hold: return "hold";
  }
  return "?";
}

class RosWorld final : public physics::World {
public:
  RosWorld(std::unique_ptr<physics::World> model, std::unique_ptr<RobotSession> session, RosWorldOptions options)
    : model_(std::move(model)), session_(std::move(session)), options_(options) {}

  physics::RobotIndex add_robot(const std::string& name, const physics::BodySpec& body,
                                const physics::Pose& start) override {
    model_->add_robot(name, body, start);
    Robot r;
    r.name = name;
    r.link = session_->robot(name);
    r.state.pose = start;
    robots_.push_back(std::move(r));
    return robots_.size() - 1;
  }
  std::size_t robot_count() const override { return robots_.size(); }
  const std::string& robot_name(physics::RobotIndex i) const override { return robots_.at(i).name; }

  physics::PathEstimate estimate_path(physics::RobotIndex i, const physics::Vec3& from, const physics::Vec3& to,
                                      bool airborne) override {
    return model_->estimate_path(i, from, to, airborne);
  }

  void command(physics::RobotIndex i, const physics::MotionCommand& cmd) override {
    Robot& r = robots_.at(i);
    r.command = cmd;
    ++r.commands;
    r.state.motion = {MotionPhase::active, {}, 0.0, 0.0};
    switch (cmd.kind) {
      case MotionKind::navigate:
        r.waited = 0.0;
        r.goal = Goal::waiting;
        send_when_connected(r);
        return;
      case MotionKind::hold:
        if (r.goal == Goal::sent) r.link->cancel_goal();
        r.goal = Goal::none;
        r.state.motion.phase = MotionPhase::succeeded;
        return;
      default:
        r.goal = Goal::none;
        fail(r, std::string("unsupported: ") + kind_name(cmd.kind) +
                  " on the ros backend (move_base drives ground robots only)");
    }
  }

  void step(double dt) override {
    time_ += dt;
    session_->spin();
    for (Robot& r : robots_) {
      read_pose(r);
      if (r.state.motion.phase != MotionPhase::active) continue;
      r.state.motion.elapsed += dt;
      if (r.goal == Goal::waiting) {
        r.waited += dt;
        send_when_connected(r);
        if (r.goal == Goal::waiting && r.waited >= options_.server_timeout)
          fail(r, "no action server: " + r.link->action_name() + " did not answer within " +
                    seconds(options_.server_timeout) + " s");
      } else if (r.goal == Goal::sent) {
        follow_goal(r);
      }
      if (r.state.motion.phase == MotionPhase::active && r.state.motion.elapsed > r.command.timeout) {
        if (r.goal == Goal::sent) r.link->cancel_goal();
        fail(r, "timeout");
      }
    }
  }

  const physics::RobotState& robot(physics::RobotIndex i) const override { return robots_.at(i).state; }
  // move_base plans its own path, which hemuro does not hear: the line to the goal stands for it.
  physics::FollowedPath followed_path(physics::RobotIndex i) const override {
    const Robot& r = robots_.at(i);
    if (r.state.motion.phase != MotionPhase::active || r.command.kind != MotionKind::navigate) return {r.commands, {}};
    const physics::Vec3& at = r.state.pose.position;
    return {r.commands, {at, physics::Vec3(r.command.target.x(), r.command.target.y(), at.z())}};
  }
  physics::ContactCounts contacts() const override { return {}; }
  double time() const override { return time_; }
  physics::RayHit ray_test(const physics::Vec3& from, const physics::Vec3& to) const override {
    return model_->ray_test(from, to);
  }
  bool live() const override { return true; }
  std::optional<double> measured_battery(physics::RobotIndex i) const override { return robots_.at(i).link->battery(); }

private:
  enum class Goal { none, waiting, sent };

  struct Robot {
    std::string name;
    std::unique_ptr<RobotLink> link;
    physics::RobotState state;
    physics::MotionCommand command;
    Goal goal = Goal::none;
    double waited = 0.0;       // [s] for the action server
    std::uint64_t commands = 0;  // given so far: the followed path's revision
    bool has_reading = false;  // a pose came from the robot (before: the scenario's start)
  };

  void send_when_connected(Robot& r) {
    if (r.goal != Goal::waiting || !r.link->server_connected()) return;
    r.link->send_goal({r.command.target.x(), r.command.target.y(), r.command.target.z(), r.state.pose.yaw});
    r.goal = Goal::sent;
  }

  void follow_goal(Robot& r) {
    const GoalStatus s = r.link->goal();
    const std::string words = s.text.empty() ? std::string{} : ": " + s.text;
    switch (s.phase) {
      case GoalPhase::succeeded:
        r.goal = Goal::none;
        r.state.motion.phase = MotionPhase::succeeded;
        return;
      case GoalPhase::aborted: return fail(r, "aborted by " + r.link->action_name() + words);
      case GoalPhase::rejected: return fail(r, "rejected by " + r.link->action_name() + words);
      case GoalPhase::cancelled: return fail(r, "cancelled by " + r.link->action_name() + words);
      case GoalPhase::lost: return fail(r, "lost: " + r.link->action_name() + " went away");
      case GoalPhase::none:
      case GoalPhase::pending:
      case GoalPhase::active: return;
    }
  }

  void fail(Robot& r, std::string why) {
    r.goal = Goal::none;
    r.state.motion.phase = MotionPhase::failed;
    r.state.motion.failure = std::move(why);
  }

  void read_pose(Robot& r) {
    const auto reading = r.link->pose();
    if (!reading) return;
    const physics::Vec3 now{reading->pose.x, reading->pose.y, reading->pose.z};
    if (r.has_reading) {
      const double travelled = (now - r.state.pose.position).head<2>().norm();
      r.state.odometer += travelled;
      if (r.state.motion.phase == MotionPhase::active) r.state.motion.distance += travelled;
    }
    r.has_reading = true;
    r.state.pose.position = now;
    r.state.pose.yaw = reading->pose.yaw;
    r.state.velocity = {reading->vx, reading->vy, 0.0};
  }

  std::unique_ptr<physics::World> model_;
  std::unique_ptr<RobotSession> session_;
  RosWorldOptions options_;
  std::vector<Robot> robots_;
  double time_ = 0.0; // [s] simulated since creation
};

} // namespace

std::unique_ptr<physics::World> make_ros_world(std::unique_ptr<physics::World> model,
                                               std::unique_ptr<RobotSession> session, RosWorldOptions options) {
  return std::make_unique<RosWorld>(std::move(model), std::move(session), options);
}

} // namespace hemuro::ros_bridge
