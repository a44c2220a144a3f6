#include "physics/world.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hemuro::physics {
namespace {

using test::clover_body;
using test::empty_world;
using test::generic_robot;
using test::make_command;
using test::pose_at;
using test::run_until_done;

TEST(KinematicWorld, GenericRobotCoversTenMetresInAboutTenSeconds) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(10, 0, 0)));
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::active);
  run_until_done(*world, robot, 60.0);

  const RobotState& state = world->robot(robot);
  EXPECT_EQ(state.motion.phase, MotionPhase::succeeded);
  EXPECT_LT((state.pose.position - Vec3(10, 0, 0)).norm(), 0.1);
  EXPECT_NEAR(world->time(), 9.9, 0.06);
  EXPECT_NEAR(state.odometer, 9.9, 0.06);
  EXPECT_DOUBLE_EQ(state.motion.distance, state.odometer);
  EXPECT_FALSE(state.airborne);
  EXPECT_DOUBLE_EQ(state.airborne_time, 0.0);
}

TEST(KinematicWorld, TurnsInPlaceTowardsAGoalBehind) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(-5, 0, 0)));
  world->step(0.5); // 0.75 rad of the pi turn: no forward motion yet (cos of error < 0)
  EXPECT_NEAR(world->robot(robot).pose.position.norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(world->robot(robot).pose.yaw), 0.75, 1e-9);
  run_until_done(*world, robot, 60.0);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  // pi / 1.5 rad/s to turn, then 4.9 m at up to 1 m/s while the heading settles.
  EXPECT_GT(world->time(), 4.9 + std::numbers::pi / 1.5 - 1.0);
  EXPECT_LT(world->time(), 4.9 + std::numbers::pi / 1.5 + 0.2);
}

TEST(KinematicWorld, SpeedScaleSlowsTheRobot) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  MotionCommand cmd = make_command(MotionKind::navigate, Vec3(10, 0, 0));
  cmd.speed_scale = 0.5;
  world->command(robot, cmd);
  run_until_done(*world, robot, 60.0);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  EXPECT_NEAR(world->time(), 19.8, 0.11);
}

TEST(KinematicWorld, FailsWithTimeoutAndStops) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(100, 0, 0), 5.0));
  run_until_done(*world, robot, 60.0);
  const RobotState& state = world->robot(robot);
  EXPECT_EQ(state.motion.phase, MotionPhase::failed);
  EXPECT_EQ(state.motion.failure, "timeout");
  EXPECT_NEAR(world->time(), 5.0, 0.051);
  const Vec3 stopped_at = state.pose.position;
  EXPECT_NEAR(stopped_at.x(), 5.0, 0.06);
  world->step(1.0);
  EXPECT_EQ(world->robot(robot).pose.position, stopped_at);
  EXPECT_EQ(world->robot(robot).velocity, Vec3::Zero());
}

TEST(KinematicWorld, NewCommandReplacesTheOldOne) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(10, 0, 0)));
  for (int i = 0; i < 40; ++i) world->step(0.05);
  EXPECT_NEAR(world->robot(robot).motion.distance, 2.0, 1e-9);

  world->command(robot, make_command(MotionKind::navigate, Vec3(2, 5, 0)));
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::active);
  EXPECT_DOUBLE_EQ(world->robot(robot).motion.distance, 0.0);
  EXPECT_DOUBLE_EQ(world->robot(robot).motion.elapsed, 0.0);
  run_until_done(*world, robot, 60.0);
  const RobotState& state = world->robot(robot);
  EXPECT_EQ(state.motion.phase, MotionPhase::succeeded);
  EXPECT_LT((state.pose.position - Vec3(2, 5, 0)).norm(), 0.1);
  EXPECT_GT(state.motion.distance, 4.85); // an arc: it turns 90 degrees while driving
  EXPECT_LT(state.motion.distance, 5.3);
  EXPECT_NEAR(state.odometer, 2.0 + state.motion.distance, 1e-9);
}

TEST(KinematicWorld, CommandOnAFinishedRobotStartsANewMotion) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(3, 0, 0)));
  run_until_done(*world, robot, 60.0);
  ASSERT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  world->command(robot, make_command(MotionKind::navigate, Vec3(3, 3, 0)));
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::active);
  run_until_done(*world, robot, 60.0);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  EXPECT_LT((world->robot(robot).pose.position - Vec3(3, 3, 0)).norm(), 0.1);
}

TEST(KinematicWorld, HoldStopsTheRobot) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(10, 0, 0)));
  world->step(1.0);
  world->command(robot, make_command(MotionKind::hold, Vec3::Zero()));
  const Vec3 at = world->robot(robot).pose.position;
  world->step(0.05);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  world->step(2.0);
  EXPECT_EQ(world->robot(robot).pose.position, at);
}

TEST(KinematicWorld, EstimateIsTheStraightLine) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  const PathEstimate estimate = world->estimate_path(robot, Vec3(1, 1, 0), Vec3(4, 5, 0), false);
  EXPECT_TRUE(estimate.reachable);
  EXPECT_DOUBLE_EQ(estimate.length, 5.0);
}

TEST(KinematicWorld, QuadrotorTakesOffFliesAndLands) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(0, 0));
  EXPECT_FALSE(world->robot(uav).airborne);

  world->command(uav, make_command(MotionKind::fly_to, Vec3(5, 0, 0)));
  EXPECT_EQ(world->robot(uav).motion.phase, MotionPhase::failed);
  EXPECT_NE(world->robot(uav).motion.failure.find("unsupported"), std::string::npos);

  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, 1.5)));
  run_until_done(*world, uav, 60.0);
  EXPECT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded);
  EXPECT_TRUE(world->robot(uav).airborne);
  EXPECT_NEAR(world->robot(uav).pose.position.z(), 1.5, 1e-9);
  EXPECT_NEAR(world->time(), 3.0, 0.051);

  world->command(uav, make_command(MotionKind::fly_to, Vec3(10, 0, 0)));
  run_until_done(*world, uav, 60.0);
  EXPECT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded);
  EXPECT_NEAR(world->robot(uav).pose.position.x(), 10.0, 1e-9);
  EXPECT_NEAR(world->robot(uav).pose.position.z(), 1.5, 1e-9); // fly_to keeps the altitude
  EXPECT_NEAR(world->robot(uav).motion.elapsed, 12.5, 0.051);

  world->command(uav, make_command(MotionKind::land, Vec3::Zero()));
  run_until_done(*world, uav, 60.0);
  const RobotState& state = world->robot(uav);
  EXPECT_EQ(state.motion.phase, MotionPhase::succeeded);
  EXPECT_FALSE(state.airborne);
  EXPECT_NEAR(state.pose.position.z(), 0.0, 1e-9);
  EXPECT_NEAR(state.odometer, 13.0, 1e-6);
  EXPECT_NEAR(state.airborne_time, 18.5, 0.11);
  EXPECT_NEAR(world->time(), 18.5, 0.11);
}

TEST(KinematicWorld, HoveringCountsAsAirborneTime) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(0, 0));
  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, 1.0)));
  run_until_done(*world, uav, 60.0);
  const double after_take_off = world->robot(uav).airborne_time;
  world->step(10.0);
  EXPECT_NEAR(world->robot(uav).airborne_time - after_take_off, 10.0, 1e-9);
}

TEST(KinematicWorld, GroundRobotRejectsFlightCommands) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  for (MotionKind kind : {MotionKind::take_off, MotionKind::fly_to, MotionKind::land}) {
    world->command(robot, make_command(kind, Vec3(1, 1, 1)));
    EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::failed);
    EXPECT_EQ(world->robot(robot).motion.failure.rfind("unsupported", 0), 0u);
  }
}

TEST(KinematicWorld, LargeStepsStillArrive) {
  auto world = make_kinematic_world(empty_world());
  const RobotIndex robot = world->add_robot("r0", generic_robot(), pose_at(0, 0));
  world->command(robot, make_command(MotionKind::navigate, Vec3(3, 4, 0)));
  run_until_done(*world, robot, 60.0, 1.0);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::succeeded);
  EXPECT_LT((world->robot(robot).pose.position - Vec3(3, 4, 0)).norm(), 0.1);
}

TEST(KinematicWorld, IsDeterministic) {
  auto run = [] {
    auto world = make_kinematic_world(empty_world());
    const RobotIndex a = world->add_robot("a", generic_robot(), pose_at(0, 0, 0.3));
    const RobotIndex b = world->add_robot("b", clover_body(), pose_at(1, 1));
    world->command(a, make_command(MotionKind::navigate, Vec3(-3, 7, 0)));
    world->command(b, make_command(MotionKind::take_off, Vec3(0, 0, 1.2)));
    for (int i = 0; i < 100; ++i) world->step(0.05);
    world->command(b, make_command(MotionKind::fly_to, Vec3(4, -2, 0)));
    for (int i = 0; i < 200; ++i) world->step(0.05);
    return std::make_pair(world->robot(a), world->robot(b));
  };
  const auto first = run();
  const auto second = run();
  EXPECT_EQ(first.first.pose.position, second.first.pose.position);
  EXPECT_EQ(first.first.pose.yaw, second.first.pose.yaw);
  EXPECT_EQ(first.first.odometer, second.first.odometer);
  EXPECT_EQ(first.second.pose.position, second.second.pose.position);
  EXPECT_EQ(first.second.airborne_time, second.second.airborne_time);
}

TEST(KinematicWorld, UnknownRobotThrows) {
  auto world = make_kinematic_world(empty_world());
  EXPECT_THROW(world->robot(0), std::out_of_range);
}

} // namespace
} // namespace hemuro::physics
