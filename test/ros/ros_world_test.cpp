// The ros backend's world against a scripted robot link (no ROS needed): goals sent when the action
// server is there, the server's verdicts as motion outcomes, odometry as pose and odometer, battery
// readings passed on, and the model world's path estimates.

#include "physics/static_world.hpp"
#include "ros/ros_run.hpp"
#include "ros/ros_world.hpp"
#include "runtime/fleet_setup.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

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

TEST_F(RosWorldTest, TheFollowedPathIsTheLineToTheGoalWhileNavigating) {
  EXPECT_TRUE(world->followed_path(robot).points.empty());
  navigate_to(5, 2);
  const auto path = world->followed_path(robot);
  ASSERT_EQ(path.points.size(), 2u);
  EXPECT_DOUBLE_EQ(path.points[1].x(), 5);
  world->command(robot, physics::MotionCommand{});
  EXPECT_TRUE(world->followed_path(robot).points.empty());
  EXPECT_NE(world->followed_path(robot).revision, 0u);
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

namespace hemuro::ros_bridge {
namespace {

TEST(RosRun, TheRosBackendRunsInRealTimeOnly) {
  const auto run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty_ros.yaml");
  EXPECT_EQ(run.backend, "ros");
  runtime::RunOptions options;
  try {
    use_ros_backend(run, options);
    FAIL() << "a virtual-time run on the ros backend was set up";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("real time only"), std::string::npos) << e.what();
  }
  EXPECT_THROW(runtime::run_scenario(run, options), std::invalid_argument);
}

TEST(RosRun, OtherBackendsAreLeftAlone) {
  const auto run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty.yaml");
  runtime::RunOptions options;
  EXPECT_EQ(use_ros_backend(run, options), nullptr);
  EXPECT_FALSE(options.make_world);
  EXPECT_FALSE(options.control);
}

} // namespace
} // namespace hemuro::ros_bridge

namespace hemuro::ros_bridge {
namespace {

// A kinematic world whose robots report a battery, as real robots do: the world actor's level follows
// the reading, not the model, and the world is stepped while nothing moves.
class MeasuredWorld final : public physics::World {
public:
  explicit MeasuredWorld(std::unique_ptr<physics::World> inner) : inner_(std::move(inner)) {}
  physics::RobotIndex add_robot(const std::string& n, const physics::BodySpec& b, const physics::Pose& p) override {
    return inner_->add_robot(n, b, p);
  }
  std::size_t robot_count() const override { return inner_->robot_count(); }
  const std::string& robot_name(physics::RobotIndex i) const override { return inner_->robot_name(i); }
  physics::PathEstimate estimate_path(physics::RobotIndex i, const physics::Vec3& a, const physics::Vec3& b,
                                      bool air) override {
    return inner_->estimate_path(i, a, b, air);
  }
  void command(physics::RobotIndex i, const physics::MotionCommand& c) override { inner_->command(i, c); }
  void step(double dt) override {
    inner_->step(dt);
    ++steps;
  }
  const physics::RobotState& robot(physics::RobotIndex i) const override { return inner_->robot(i); }
  physics::FollowedPath followed_path(physics::RobotIndex i) const override { return inner_->followed_path(i); }
  physics::ContactCounts contacts() const override { return inner_->contacts(); }
  double time() const override { return inner_->time(); }
  physics::RayHit ray_test(const physics::Vec3& a, const physics::Vec3& b) const override { return inner_->ray_test(a, b); }
  bool live() const override { return true; }
  std::optional<double> measured_battery(physics::RobotIndex i) const override {
    if (inner_->robot_name(i) == "Robo0") return 55.0;
    return std::nullopt;
  }
  std::size_t steps = 0;

private:
  std::unique_ptr<physics::World> inner_;
};

TEST(WorldActor, FollowsMeasuredBatteriesAndStepsALiveWorld) {
  auto run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty.yaml");
  runtime::RunOptions options;
  std::shared_ptr<MeasuredWorld> world;
  options.make_world = [&world](const runtime::PreparedRun& r) {
    world = std::make_shared<MeasuredWorld>(physics::make_kinematic_world(r.compiled));
    runtime::add_robots(r, *world);
    return world;
  };
  const auto result = runtime::run_scenario(run, options);
  EXPECT_EQ(result.summary.missions_completed, 4u);
  ASSERT_TRUE(world);
  // Stepped at 20 Hz all the run long, not only while something moved.
  EXPECT_GE(static_cast<double>(world->steps), 0.95 * 20.0 * result.summary.sim_end_s);
  bool robo0 = false;
  for (const auto& e : result.history) {
    if (e.kind != history::Kind::robot_sample || e.time <= 0.0) continue;
    if (e.robot == "Robo0") {
      robo0 = true;
      // The reading, or for one sample the reading less a task step's fixed cost (1 %), until the next.
      EXPECT_LE(e.battery, 55.0) << "at " << e.time;
      EXPECT_GE(e.battery, 54.0) << "at " << e.time;
    } else {
      EXPECT_GT(e.battery, 55.0);  // the model's: Robo1 starts at 100 % and drains little
    }
  }
  EXPECT_TRUE(robo0);
}

} // namespace
} // namespace hemuro::ros_bridge
