// Parked robots make way in the Bullet backend: one in a bottleneck on another's
// only path steps aside, one at the end of a dead end cannot, and a command
// given while it steps aside wins. (The hospital case, a robot parked at another's
// goal, is in hospital_world_test.cpp.)

#include "physics/world.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace hemuro::physics {
namespace {

using test::make_command;
using test::pioneer_body;
using test::pose_at;
using test::rosbot_body;
using test::WorldBuilder;

// Two 4 x 6 m rooms (x -6..-2 and 2..6, y -3..3) joined by a 4 m corridor 1 m wide (y -0.5..0.5):
// a Pioneer and a ROSbot cannot pass each other in it.
WorldBuilder rooms_with_a_bottleneck() {
  WorldBuilder builder("bottleneck");
  builder.floor();
  for (double side : {-1.0, 1.0}) {
    const double inner = 2.0 * side, outer = 6.0 * side;
    builder.wall_x(std::min(inner, outer), std::max(inner, outer), -3.0);
    builder.wall_x(std::min(inner, outer), std::max(inner, outer), 3.0);
    builder.wall_y(-3.0, 3.0, outer);
    builder.wall_y(-3.0, -0.55, inner).wall_y(0.55, 3.0, inner);
  }
  builder.wall_x(-2.0, 2.0, -0.55).wall_x(-2.0, 2.0, 0.55);
  return builder;
}

// A 4 x 4 m room (x -4..0, y -2..2) with a dead-end corridor 0.8 m wide (y -0.4..0.4) from x 0 to 4:
// one ROSbot wide.
WorldBuilder room_with_a_dead_end() {
  WorldBuilder builder("dead end");
  builder.floor().wall_x(-4, 0, -2).wall_x(-4, 0, 2).wall_y(-2, 2, -4);
  builder.wall_y(-2, -0.45, 0).wall_y(0.45, 2, 0);
  builder.wall_x(0, 4, -0.45).wall_x(0, 4, 0.45).wall_y(-0.45, 0.45, 4);
  return builder;
}

// Steps until no listed robot is active or `limit` seconds pass; the least gap between any two
// robots of the world (centre distance less the sum of radii) over the run.
double run_robots(World& world, const std::vector<RobotIndex>& robots, const std::vector<double>& radii, double limit) {
  double least_gap = 1e9;
  const double end = world.time() + limit;
  auto active = [&] {
    return std::any_of(robots.begin(), robots.end(),
                       [&](RobotIndex r) { return world.robot(r).motion.phase == MotionPhase::active; });
  };
  while (active() && world.time() < end) {
    world.step(0.05);
    for (std::size_t a = 0; a < world.robot_count(); ++a)
      for (std::size_t b = a + 1; b < world.robot_count(); ++b)
        least_gap = std::min(least_gap, (world.robot(a).pose.position - world.robot(b).pose.position).head<2>().norm() -
                                            radii[a] - radii[b]);
  }
  return least_gap;
}

TEST(BulletYield, ParkedRobotInABottleneckStepsAsideIntoTheRoomAndTheOtherPasses) {
  const auto shared = rooms_with_a_bottleneck().build();
  auto run = [&shared] {
    auto world = make_bullet_world(shared);
    const RobotIndex mover = world->add_robot("mover", pioneer_body(), pose_at(-5, 0));
    const RobotIndex parked = world->add_robot("parked", rosbot_body(), pose_at(0, 0));
    const Vec3 goal(5, 2, 0);
    world->command(mover, make_command(MotionKind::navigate, goal));
    const double least_gap = run_robots(*world, {mover}, {0.3, 0.2}, 120.0);
    for (int i = 0; i < 100; ++i) world->step(0.05);

    const RobotState& arrived = world->robot(mover);
    EXPECT_EQ(arrived.motion.phase, MotionPhase::succeeded) << arrived.motion.failure;
    EXPECT_LT((arrived.pose.position - goal).head<2>().norm(), pioneer_body().limits.arrival_tolerance);
    const RobotState& aside = world->robot(parked);
    EXPECT_EQ(aside.displacements, 1u);
    EXPECT_GT(aside.pose.position.x(), 2.0 + 0.2); // out of the corridor, into the room beyond
    EXPECT_EQ(aside.motion.phase, MotionPhase::idle);
    EXPECT_DOUBLE_EQ(aside.motion.distance, 0.0);
    const double moved = aside.pose.position.head<2>().norm(); // from (0, 0)
    EXPECT_GE(aside.odometer, moved);
    EXPECT_LT(aside.odometer, 1.5 * moved); // straight out of the corridor and aside
    EXPECT_GT(least_gap, 0.0);
    EXPECT_EQ(world->contacts().robot_robot, 0u);
    EXPECT_EQ(world->contacts().robot_world, 0u);
    return std::make_pair(arrived, aside);
  };
  const auto first = run();
  const auto second = run(); // deterministic
  EXPECT_EQ(first.first.pose.position, second.first.pose.position);
  EXPECT_EQ(first.second.pose.position, second.second.pose.position);
  EXPECT_EQ(first.second.odometer, second.second.odometer);
}

TEST(BulletYield, ParkedRobotAtTheEndOfADeadEndCannotMakeWayAndTheOtherFailsAsStuck) {
  BulletOptions options;
  options.stuck_timeout = 10.0;
  auto world = make_bullet_world(room_with_a_dead_end().build(), options);
  const RobotIndex mover = world->add_robot("mover", rosbot_body(), pose_at(-2, 0));
  const RobotIndex parked = world->add_robot("parked", rosbot_body(), pose_at(3.4, 0));
  world->command(mover, make_command(MotionKind::navigate, Vec3(3.4, 0, 0)));
  ASSERT_EQ(world->robot(mover).motion.phase, MotionPhase::active) << world->robot(mover).motion.failure;
  const double least_gap = run_robots(*world, {mover}, {0.2, 0.2}, 120.0);

  const RobotState& state = world->robot(mover);
  EXPECT_EQ(state.motion.phase, MotionPhase::failed);
  EXPECT_EQ(state.motion.failure.rfind("stuck", 0), 0u) << state.motion.failure;
  EXPECT_LT(world->time(), 5.4 / 0.5 + options.stuck_timeout + 3.0);
  const RobotState& stayed = world->robot(parked);
  EXPECT_EQ(stayed.displacements, 0u);
  EXPECT_EQ(stayed.odometer, 0.0);
  EXPECT_EQ(stayed.motion.phase, MotionPhase::idle);
  EXPECT_GT(least_gap, 0.0);
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST(BulletYield, ACommandGivenWhileSteppingAsideWinsAtOnce) {
  auto world = make_bullet_world(rooms_with_a_bottleneck().build());
  const RobotIndex mover = world->add_robot("mover", pioneer_body(), pose_at(-5, 0));
  const RobotIndex parked = world->add_robot("parked", rosbot_body(), pose_at(0, 0));
  world->command(mover, make_command(MotionKind::navigate, Vec3(5, 2, 0)));
  while (world->robot(parked).odometer < 0.5 && world->time() < 60.0) world->step(0.05);
  ASSERT_EQ(world->robot(parked).displacements, 1u);
  ASSERT_EQ(world->robot(parked).motion.phase, MotionPhase::idle);

  const Vec3 errand(5, -2, 0);
  world->command(parked, make_command(MotionKind::navigate, errand));
  EXPECT_EQ(world->robot(parked).motion.phase, MotionPhase::active) << world->robot(parked).motion.failure;
  const double least_gap = run_robots(*world, {mover, parked}, {0.3, 0.2}, 120.0);
  EXPECT_EQ(world->robot(parked).motion.phase, MotionPhase::succeeded) << world->robot(parked).motion.failure;
  EXPECT_LT((world->robot(parked).pose.position - errand).head<2>().norm(), rosbot_body().limits.arrival_tolerance);
  EXPECT_EQ(world->robot(mover).motion.phase, MotionPhase::succeeded) << world->robot(mover).motion.failure;
  EXPECT_EQ(world->robot(parked).displacements, 1u);
  EXPECT_GT(least_gap, 0.0);
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

} // namespace
} // namespace hemuro::physics
