// Give-way between moving robots cannot deadlock (Bullet backend, an open plane): two robots head on,
// which wait for each other until one steps aside, and three whose paths cross in a pinwheel, where
// "the one farther from the conflict gives way" alone would have each wait for the next.

#include "physics/world.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace hemuro::physics {
namespace {

using test::generic_robot;
using test::make_command;
using test::pose_at;
using Vec2 = Eigen::Vector2d;

struct Crossing {
  std::vector<RobotState> robots;
  double least_gap = 1e9; // [m] centre distance less the sum of radii, over the run
  ContactCounts contacts;
};

// Sends every robot of `starts` to its goal on an obstacle-free floor and steps until all are done.
Crossing cross(const std::vector<Pose>& starts, const std::vector<Vec3>& goals, double limit = 120.0) {
  auto world = make_bullet_world(test::empty_world());
  const BodySpec body = generic_robot(); // radius 0.25
  for (std::size_t i = 0; i < starts.size(); ++i) world->add_robot("R" + std::to_string(i), body, starts[i]);
  for (std::size_t i = 0; i < starts.size(); ++i) world->command(i, make_command(MotionKind::navigate, goals[i]));
  Crossing out;
  const auto active = [&] {
    for (std::size_t i = 0; i < starts.size(); ++i)
      if (world->robot(i).motion.phase == MotionPhase::active) return true;
    return false;
  };
  while (active() && world->time() < limit) {
    world->step(0.05);
    for (std::size_t a = 0; a < starts.size(); ++a)
      for (std::size_t b = a + 1; b < starts.size(); ++b)
        out.least_gap = std::min(out.least_gap, (world->robot(a).pose.position - world->robot(b).pose.position)
                                                      .head<2>()
                                                      .norm() -
                                                  2 * body.radius);
  }
  for (std::size_t i = 0; i < starts.size(); ++i) out.robots.push_back(world->robot(i));
  out.contacts = world->contacts();
  return out;
}

void expect_all_arrived(const Crossing& run, const std::vector<Vec3>& goals) {
  for (std::size_t i = 0; i < run.robots.size(); ++i) {
    EXPECT_EQ(run.robots[i].motion.phase, MotionPhase::succeeded) << "R" << i << ": " << run.robots[i].motion.failure;
    EXPECT_LT((run.robots[i].pose.position - goals[i]).head<2>().norm(), generic_robot().limits.arrival_tolerance) << i;
  }
  EXPECT_GT(run.least_gap, 0.0);
  EXPECT_EQ(run.contacts.robot_robot, 0u);
}

void expect_same(const Crossing& a, const Crossing& b) {
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].pose.position, b.robots[i].pose.position) << i;
    EXPECT_EQ(a.robots[i].odometer, b.robots[i].odometer) << i;
  }
}

TEST(BulletTraffic, TwoRobotsHeadOnOnAnOpenPlaneBothArrive) {
  // Each drives along the same line into the other: one gives way, and then stands in the other's way,
  // so each waits for the other until one of them steps aside.
  const std::vector<Pose> starts = {pose_at(0, 0), pose_at(8, 0, std::numbers::pi)};
  const std::vector<Vec3> goals = {Vec3(8, 0, 0), Vec3(0, 0, 0)};
  const Crossing first = cross(starts, goals);
  expect_all_arrived(first, goals);
  expect_same(first, cross(starts, goals));
}

// Robot k drives along the heading 120 k degrees, on a line `offset` off the centre: the three lines cross in a
// small triangle, and each robot meets one of the others' lines before the other does and the third's after.
std::pair<std::vector<Pose>, std::vector<Vec3>> pinwheel(double offset, double reach) {
  std::vector<Pose> starts;
  std::vector<Vec3> goals;
  for (int k = 0; k < 3; ++k) {
    const double heading = 2.0 * std::numbers::pi * k / 3.0;
    const Vec2 along(std::cos(heading), std::sin(heading)), side(-std::sin(heading), std::cos(heading));
    const Vec2 start = side * offset - along * reach, goal = side * offset + along * reach;
    starts.push_back(pose_at(start.x(), start.y(), heading));
    goals.emplace_back(goal.x(), goal.y(), 0.0);
  }
  return {starts, goals};
}

TEST(BulletTraffic, ThreeRobotsWhoseWaysCrossInAPinwheelAllArrive) {
  for (double offset : {0.3, 0.5}) {
    const auto [starts, goals] = pinwheel(offset, 5.0);
    const Crossing first = cross(starts, goals);
    SCOPED_TRACE(offset);
    expect_all_arrived(first, goals);
    expect_same(first, cross(starts, goals));
  }
}

// `count` robots on a circle of `radius`, each bound for the point opposite: every way passes the centre.
std::pair<std::vector<Pose>, std::vector<Vec3>> swap_across(int count, double radius) {
  std::vector<Pose> starts;
  std::vector<Vec3> goals;
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    const Vec2 at = radius * Vec2(std::cos(angle), std::sin(angle));
    starts.push_back(pose_at(at.x(), at.y(), angle + std::numbers::pi));
    goals.emplace_back(-at.x(), -at.y(), 0.0);
  }
  return {starts, goals};
}

TEST(BulletTraffic, ThreeRobotsSwappingAcrossACircleAllArrive) {
  for (double radius : {3.0, 4.0}) {
    const auto [starts, goals] = swap_across(3, radius);
    SCOPED_TRACE(radius);
    const Crossing first = cross(starts, goals);
    expect_all_arrived(first, goals);
    expect_same(first, cross(starts, goals));
  }
}

TEST(BulletTraffic, TwelveRobotsSwappingAcrossACircleAllArrive) {
  const auto [starts, goals] = swap_across(12, 6.0);
  expect_all_arrived(cross(starts, goals, 300.0), goals);
}

} // namespace
} // namespace hemuro::physics
