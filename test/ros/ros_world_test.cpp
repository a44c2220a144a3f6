// The ros backend's world against a scripted robot link (no ROS needed): goals sent when the action
// server is there, the server's verdicts as motion outcomes, odometry as pose and odometer, battery
// readings passed on, and the model world's path estimates.

#include "physics/static_world.hpp"
#include "ros/ros_world.hpp"

#include <gtest/gtest.h>

#include <map>

namespace hemuro::ros_bridge {
namespace {

struct Script {
  bool connected = true;
  std::vector<PlanarPose> goals;
  int cancels = 0;
  GoalStatus status;
  std::optional<PoseReading> pose;
  std::optional<double> battery;
  int spins = 0;
};

class ScriptedLink final : public RobotLink {
public:
  ScriptedLink(std::string name, Script& s) : action_("/" + name + "/move_base"), s_(s) {}
  const std::string& action_name() const override { return action_; }
  bool server_connected() const override { return s_.connected; }
  void send_goal(const PlanarPose& goal) override {
    s_.goals.push_back(goal);
    s_.status = {GoalPhase::pending, {}};
  }
  void cancel_goal() override { ++s_.cancels; }
  GoalStatus goal() const override { return s_.status; }
  std::optional<PoseReading> pose() const override { return s_.pose; }
  std::optional<double> battery() const override { return s_.battery; }

private:
  std::string action_;
  Script& s_;
};

class ScriptedSession final : public RobotSession {
public:
  explicit ScriptedSession(std::map<std::string, Script>& scripts) : scripts_(scripts) {}
  std::unique_ptr<RobotLink> robot(const std::string& name) override {
    return std::make_unique<ScriptedLink>(name, scripts_[name]);
  }
  void spin() override {
    for (auto& [name, s] : scripts_) ++s.spins;
  }

private:
  std::map<std::string, Script>& scripts_;
};

class RosWorldTest : public ::testing::Test {
protected:
  void SetUp() override {
    world = make_ros_world(physics::make_kinematic_world(physics::make_empty_world({})),
                           std::make_unique<ScriptedSession>(scripts), RosWorldOptions{/*server_timeout*/ 2.0});
    physics::BodySpec body;
    physics::Pose start;
    start.position = {1, 2, 0};
    robot = world->add_robot("R", body, start);
  }
  Script& r() { return scripts["R"]; }
  void navigate_to(double x, double y) {
    physics::MotionCommand c;
    c.kind = physics::MotionKind::navigate;
    c.target = {x, y, 0};
    world->command(robot, c);
  }
  const physics::MotionStatus& motion() const { return world->robot(robot).motion; }

  std::map<std::string, Script> scripts;
  std::unique_ptr<physics::World> world;
  physics::RobotIndex robot = 0;
};

TEST_F(RosWorldTest, ANavigationGoalSucceedsWhenTheServerSaysSo) {
  navigate_to(5, 2);
  ASSERT_EQ(r().goals.size(), 1u);
  EXPECT_DOUBLE_EQ(r().goals[0].x, 5);
  EXPECT_EQ(motion().phase, physics::MotionPhase::active);
  r().status = {GoalPhase::active, {}};
  r().pose = PoseReading{{1, 2, 0, 0}, 1, 0};
  world->step(0.1);
  r().pose = PoseReading{{3, 2, 0, 0}, 1, 0};
  world->step(0.1);
  EXPECT_EQ(motion().phase, physics::MotionPhase::active);
  EXPECT_DOUBLE_EQ(world->robot(robot).pose.position.x(), 3);
  EXPECT_DOUBLE_EQ(world->robot(robot).odometer, 2);
  EXPECT_DOUBLE_EQ(motion().distance, 2);
  r().status = {GoalPhase::succeeded, {}};
  world->step(0.1);
  EXPECT_EQ(motion().phase, physics::MotionPhase::succeeded);
  EXPECT_GE(r().spins, 3);
  EXPECT_TRUE(world->live());
  EXPECT_NEAR(world->time(), 0.3, 1e-12);
}

TEST_F(RosWorldTest, AnAbortedGoalFailsTheMotionWithTheServersWords) {
  navigate_to(5, 2);
  r().status = {GoalPhase::aborted, "no valid plan"};
  world->step(0.1);
  EXPECT_EQ(motion().phase, physics::MotionPhase::failed);
  EXPECT_EQ(motion().failure, "aborted by /R/move_base: no valid plan");
}

TEST_F(RosWorldTest, AnAbsentServerFailsTheGoalAfterTheTimeout) {
  r().connected = false;
  navigate_to(5, 2);
  for (int i = 0; i < 19; ++i) world->step(0.1);
  EXPECT_EQ(motion().phase, physics::MotionPhase::active);
  EXPECT_TRUE(r().goals.empty());
  world->step(0.1);
  EXPECT_EQ(motion().phase, physics::MotionPhase::failed);
  EXPECT_EQ(motion().failure, "no action server: /R/move_base did not answer within 2 s");
}

TEST_F(RosWorldTest, AServerThatComesUpInTimeGetsTheGoal) {
  r().connected = false;
  navigate_to(5, 2);
  world->step(0.5);
  r().connected = true;
  world->step(0.5);
  ASSERT_EQ(r().goals.size(), 1u);
  EXPECT_EQ(motion().phase, physics::MotionPhase::active);
}

TEST_F(RosWorldTest, HoldCancelsTheGoalInFlight) {
  navigate_to(5, 2);
  world->command(robot, physics::MotionCommand{});
  EXPECT_EQ(r().cancels, 1);
  EXPECT_NE(motion().phase, physics::MotionPhase::active);
}

TEST_F(RosWorldTest, ALostServerAndATimeoutFail) {
  navigate_to(5, 2);
  r().status = {GoalPhase::lost, {}};
  world->step(0.1);
  EXPECT_EQ(motion().failure, "lost: /R/move_base went away");
  physics::MotionCommand c;
  c.kind = physics::MotionKind::navigate;
  c.target = {5, 2, 0};
  c.timeout = 1.0;
  world->command(robot, c);
  r().status = {GoalPhase::active, {}};
  for (int i = 0; i < 11; ++i) world->step(0.1);
  EXPECT_EQ(motion().failure, "timeout");
  EXPECT_EQ(r().cancels, 1);
}

TEST_F(RosWorldTest, FlightIsRefused) {
  physics::MotionCommand c;
  c.kind = physics::MotionKind::take_off;
  world->command(robot, c);
  EXPECT_EQ(motion().phase, physics::MotionPhase::failed);
  EXPECT_EQ(motion().failure.rfind("unsupported: take_off", 0), 0u);
  EXPECT_TRUE(r().goals.empty());
}

TEST_F(RosWorldTest, BatteryReadingsArePassedOn) {
  EXPECT_FALSE(world->measured_battery(robot).has_value());
  r().battery = 42.5;
  EXPECT_EQ(world->measured_battery(robot), 42.5);
}

TEST_F(RosWorldTest, PathsAreTheModelWorlds) {
  const auto est = world->estimate_path(robot, {0, 0, 0}, {3, 4, 0}, false);
  EXPECT_TRUE(est.reachable);
  EXPECT_DOUBLE_EQ(est.length, 5.0);
  EXPECT_EQ(world->robot_name(robot), "R");
  EXPECT_EQ(world->robot_count(), 1u);
}

} // namespace
} // namespace hemuro::ros_bridge
