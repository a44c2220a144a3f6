#include "physics/world.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

namespace hemuro::physics {
namespace {

using test::clover_body;
using test::generic_robot;
using test::make_command;
using test::pioneer_body;
using test::pose_at;
using test::rosbot_body;
using test::run_until_done;
using test::WorldBuilder;

// Two 6 x 6 m rooms side by side (x 0..6 and 6..12), a 1 m door at y 2.5..3.5
// in the wall between them; walls 0.1 m thick and 2.5 m high.
WorldBuilder two_rooms() {
  WorldBuilder builder("two rooms");
  builder.floor().wall_x(0, 12, 0).wall_x(0, 12, 6).wall_y(0, 6, 0).wall_y(0, 6, 12);
  builder.wall_y(0, 2.5, 6).wall_y(3.5, 6, 6);
  return builder;
}

// An east-west corridor 2.4 m wide (y -1.2..1.2) from x -8 to 8, crossed by a
// north-south one (x -1.2..1.2) from y -8 to 8.
WorldBuilder crossing_corridors() {
  WorldBuilder builder("crossing");
  builder.floor();
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      builder.wall_x(sx > 0 ? 1.2 : -8.0, sx > 0 ? 8.0 : -1.2, sy * 1.2);
      builder.wall_y(sy > 0 ? 1.2 : -8.0, sy > 0 ? 8.0 : -1.2, sx * 1.2);
    }
  builder.wall_y(-1.2, 1.2, -8.0).wall_y(-1.2, 1.2, 8.0).wall_x(-1.2, 1.2, -8.0).wall_x(-1.2, 1.2, 8.0);
  return builder;
}

struct Separation {
  double minimum = 1e9; // [m] least centre distance minus the sum of radii over every step
};

// Steps until every listed robot is done, recording how close any two came.
Separation run_all(World& world, const std::vector<RobotIndex>& robots, const std::vector<double>& radii,
                   double limit, double dt = 0.05) {
  Separation separation;
  const double end = world.time() + limit;
  auto active = [&] {
    return std::any_of(robots.begin(), robots.end(),
                       [&](RobotIndex r) { return world.robot(r).motion.phase == MotionPhase::active; });
  };
  while (active() && world.time() < end) {
    world.step(dt);
    for (std::size_t a = 0; a < robots.size(); ++a)
      for (std::size_t b = a + 1; b < robots.size(); ++b) {
        const double gap = (world.robot(robots[a]).pose.position - world.robot(robots[b]).pose.position).head<2>().norm() -
                           radii[a] - radii[b];
        separation.minimum = std::min(separation.minimum, gap);
      }
  }
  return separation;
}

TEST(BulletWorld, DrivesThroughADoorWithoutTouchingTheWalls) {
  for (const BodySpec& body : {rosbot_body(), pioneer_body(), generic_robot()}) {
    auto world = make_bullet_world(two_rooms().build());
    const RobotIndex robot = world->add_robot("r", body, pose_at(2, 5, -1.0));
    const Vec3 goal(10, 5, 0);
    const PathEstimate estimate = world->estimate_path(robot, world->robot(robot).pose.position, goal, false);
    ASSERT_TRUE(estimate.reachable) << estimate.reason;
    EXPECT_GT(estimate.length, (goal - Vec3(2, 5, 0)).norm() + 0.2); // it bends through the door
    world->command(robot, make_command(MotionKind::navigate, goal));
    run_until_done(*world, robot, 200.0);
    const RobotState& state = world->robot(robot);
    EXPECT_EQ(state.motion.phase, MotionPhase::succeeded) << body.model << ": " << state.motion.failure;
    EXPECT_LT((state.pose.position - goal).head<2>().norm(), body.limits.arrival_tolerance);
    EXPECT_EQ(world->contacts().robot_world, 0u) << body.model;
    // The odometer matches the planned length (less the arrival tolerance, plus the turns' arcs).
    EXPECT_NEAR(state.odometer, estimate.length, 0.04 * estimate.length) << body.model;
    // It took about as long as the path at its top speed, not much more.
    EXPECT_GT(state.motion.elapsed, estimate.length / body.limits.max_speed * 0.95) << body.model;
    EXPECT_LT(state.motion.elapsed, estimate.length / body.limits.max_speed * 1.35 + 4.0) << body.model;
  }
}

TEST(BulletWorld, TheFollowedPathBendsThroughTheDoorAndEndsWithTheMotion) {
  auto world = make_bullet_world(two_rooms().build());
  const RobotIndex robot = world->add_robot("r", rosbot_body(), pose_at(2, 5, -1.0));
  const FollowedPath idle = world->followed_path(robot);
  EXPECT_TRUE(idle.points.empty());
  world->command(robot, make_command(MotionKind::navigate, Vec3(10, 5, 0)));
  const FollowedPath path = world->followed_path(robot);
  EXPECT_NE(path.revision, idle.revision);
  ASSERT_GE(path.points.size(), 3u); // around the wall, not a straight line
  EXPECT_NEAR(path.points.front().x(), 2.0, 0.1);
  EXPECT_NEAR(path.points.back().x(), 10.0, 0.1);
  const bool through_the_door = std::any_of(path.points.begin(), path.points.end(), [](const Vec3& p) {
    return std::abs(p.x() - 6.0) < 0.3 && p.y() > 2.5 && p.y() < 3.5;
  });
  EXPECT_TRUE(through_the_door);
  run_until_done(*world, robot, 200.0);
  EXPECT_TRUE(world->followed_path(robot).points.empty());
  world->command(robot, make_command(MotionKind::navigate, Vec3(2, 5, 0)));
  EXPECT_NE(world->followed_path(robot).revision, path.revision);
}

TEST(BulletWorld, UnreachableGoalFailsAtOnceWithAReason) {
  auto world = make_bullet_world(two_rooms().wall_y(0, 6, 6.0).build()); // the door is walled up
  const RobotIndex robot = world->add_robot("r", rosbot_body(), pose_at(2, 3));
  const PathEstimate estimate = world->estimate_path(robot, Vec3(2, 3, 0), Vec3(10, 3, 0), false);
  EXPECT_FALSE(estimate.reachable);
  EXPECT_EQ(estimate.reason.rfind("unreachable: ", 0), 0u) << estimate.reason;
  world->command(robot, make_command(MotionKind::navigate, Vec3(10, 3, 0), 30.0));
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::failed);
  EXPECT_EQ(world->robot(robot).motion.failure.rfind("unreachable: ", 0), 0u) << world->robot(robot).motion.failure;

  world->command(robot, make_command(MotionKind::navigate, Vec3(6, 1, 0)));
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::failed);
  EXPECT_NE(world->robot(robot).motion.failure.find("inside an obstacle"), std::string::npos);
}

TEST(BulletWorld, FailsWithTimeout) {
  auto world = make_bullet_world(two_rooms().build());
  const RobotIndex robot = world->add_robot("r", rosbot_body(), pose_at(1, 1));
  world->command(robot, make_command(MotionKind::navigate, Vec3(11, 5, 0), 5.0));
  run_until_done(*world, robot, 60.0);
  EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::failed);
  EXPECT_EQ(world->robot(robot).motion.failure, "timeout");
  EXPECT_NEAR(world->time(), 5.0, 0.051);
}

TEST(BulletWorld, BlockedRobotFailsAsStuckWithinTheStuckTimeout) {
  // A 1 m corridor with a parked robot in the middle: no way around it.
  WorldBuilder builder("narrow");
  builder.floor().wall_x(-6, 6, -0.5).wall_x(-6, 6, 0.5).wall_y(-0.5, 0.5, -6).wall_y(-0.5, 0.5, 6);
  BulletOptions options;
  options.stuck_timeout = 10.0;
  auto world = make_bullet_world(builder.build(), options);
  const RobotIndex mover = world->add_robot("mover", rosbot_body(), pose_at(-5, 0));
  const RobotIndex parked = world->add_robot("parked", rosbot_body(), pose_at(0, 0));
  world->command(mover, make_command(MotionKind::navigate, Vec3(5, 0, 0)));
  ASSERT_EQ(world->robot(mover).motion.phase, MotionPhase::active) << world->robot(mover).motion.failure;
  const Separation separation = run_all(*world, {mover}, {0.2}, 120.0);
  (void)parked;
  const RobotState& state = world->robot(mover);
  EXPECT_EQ(state.motion.phase, MotionPhase::failed);
  EXPECT_EQ(state.motion.failure.rfind("stuck: ", 0), 0u) << state.motion.failure;
  EXPECT_NE(state.motion.failure.find("parked"), std::string::npos) << state.motion.failure;
  EXPECT_LT(world->time(), 4.0 / 0.5 + options.stuck_timeout + 5.0);
  EXPECT_LT(state.pose.position.x(), -0.4);
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  (void)separation;
}

TEST(BulletWorld, HeadOnInACorridorBothPassAndArrive) {
  auto world = make_bullet_world(crossing_corridors().build());
  const RobotIndex a = world->add_robot("a", rosbot_body(), pose_at(-6, 0, 0.0));
  const RobotIndex b = world->add_robot("b", pioneer_body(), pose_at(6, 0, 3.14159));
  world->command(a, make_command(MotionKind::navigate, Vec3(6, 0, 0)));
  world->command(b, make_command(MotionKind::navigate, Vec3(-6, 0, 0)));
  const Separation separation = run_all(*world, {a, b}, {0.2, 0.3}, 200.0);
  EXPECT_EQ(world->robot(a).motion.phase, MotionPhase::succeeded) << world->robot(a).motion.failure;
  EXPECT_EQ(world->robot(b).motion.phase, MotionPhase::succeeded) << world->robot(b).motion.failure;
  EXPECT_GT(separation.minimum, 0.0);
  EXPECT_LT(separation.minimum, 0.5); // they did pass each other
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST(BulletWorld, CrossingRobotsDoNotPassThroughEachOther) {
  auto world = make_bullet_world(crossing_corridors().build());
  const RobotIndex a = world->add_robot("a", rosbot_body(), pose_at(-6, 0, 0.0));
  const RobotIndex b = world->add_robot("b", rosbot_body(), pose_at(0, -6, 1.5708));
  world->command(a, make_command(MotionKind::navigate, Vec3(6, 0, 0)));
  world->command(b, make_command(MotionKind::navigate, Vec3(0, 6, 0)));
  const Separation separation = run_all(*world, {a, b}, {0.2, 0.2}, 200.0);
  EXPECT_EQ(world->robot(a).motion.phase, MotionPhase::succeeded) << world->robot(a).motion.failure;
  EXPECT_EQ(world->robot(b).motion.phase, MotionPhase::succeeded) << world->robot(b).motion.failure;
  EXPECT_GT(separation.minimum, 0.0);
  EXPECT_LT(separation.minimum, 0.5); // they met at the crossing
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST(BulletWorld, ContactsAreCountedAsEvents) {
  auto world = make_bullet_world(two_rooms().box(Vec3(2, 2, 0), Vec3(2.4, 2.4, 0.5), "crate").build());
  const RobotIndex touching = world->add_robot("touching", generic_robot(), pose_at(2.5, 2.2)); // radius 0.25
  world->add_robot("x", generic_robot(), pose_at(4.0, 4.0));
  world->add_robot("y", generic_robot(), pose_at(4.3, 4.0));
  world->step(0.05);
  EXPECT_EQ(world->contacts().robot_world, 1u);
  EXPECT_EQ(world->contacts().robot_robot, 1u);
  for (int i = 0; i < 20; ++i) world->step(0.05);
  EXPECT_EQ(world->contacts().robot_world, 1u); // still the same contact
  EXPECT_EQ(world->contacts().robot_robot, 1u);
  // Drive away, and back: a new contact.
  world->command(touching, make_command(MotionKind::navigate, Vec3(3.5, 2.2, 0)));
  run_until_done(*world, touching, 30.0);
  ASSERT_EQ(world->robot(touching).motion.phase, MotionPhase::succeeded) << world->robot(touching).motion.failure;
  EXPECT_EQ(world->contacts().robot_world, 1u);
}

TEST(BulletWorld, RayTestHitsStaticGeometry) {
  auto world = make_bullet_world(two_rooms().build());
  const RayHit wall = world->ray_test(Vec3(3, 1, 1), Vec3(9, 1, 1));
  ASSERT_TRUE(wall.hit);
  EXPECT_NEAR(wall.point.x(), 5.95, 1e-3);
  EXPECT_NEAR(wall.normal.x(), -1.0, 1e-3);
  const RayHit floor = world->ray_test(Vec3(3, 1, 1), Vec3(3, 1, -1));
  ASSERT_TRUE(floor.hit);
  EXPECT_NEAR(floor.fraction, 0.5, 1e-4);
  EXPECT_FALSE(world->ray_test(Vec3(3, 1, 1), Vec3(3, 4, 1)).hit); // through the door's height? no: inside the room
}

// A 10 x 10 m hall with a 2.2 m tall shelf across the middle (x 4.5..5.5, y 1..9).
WorldBuilder hall_with_shelf() {
  WorldBuilder builder("hall");
  builder.floor().wall_x(0, 10, 0, 0.1, 6).wall_x(0, 10, 10, 0.1, 6).wall_y(0, 10, 0, 0.1, 6).wall_y(0, 10, 10, 0.1, 6);
  builder.box(Vec3(4.5, 1, 0), Vec3(5.5, 9, 2.2), "shelf");
  return builder;
}

TEST(BulletWorld, QuadrotorFliesOverAShelfAndLandsAtItsBase) {
  auto world = make_bullet_world(hall_with_shelf().build());
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(2, 5));
  const Vec3 base(2, 5, 0), area(8, 5, 0);
  const PathEstimate estimate = world->estimate_path(uav, base, area, true);
  ASSERT_TRUE(estimate.reachable) << estimate.reason;
  EXPECT_GT(estimate.length, 6.0 + 2 * (2.2 - 1.5)); // climbs over and back down

  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, 1.5)));
  run_until_done(*world, uav, 30.0);
  ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded);
  EXPECT_TRUE(world->robot(uav).airborne);

  double over_shelf = 0.0; // [m] lowest altitude while above the shelf
  bool seen = false;
  auto fly = [&](const Vec3& target) {
    world->command(uav, make_command(MotionKind::fly_to, target));
    ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::active) << world->robot(uav).motion.failure;
    while (world->robot(uav).motion.phase == MotionPhase::active && world->time() < 200.0) {
      world->step(0.05);
      const Vec3& p = world->robot(uav).pose.position;
      if (p.x() > 4.5 - 0.2 && p.x() < 5.5 + 0.2) {
        over_shelf = seen ? std::min(over_shelf, p.z()) : p.z();
        seen = true;
      }
    }
    ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded) << world->robot(uav).motion.failure;
    EXPECT_LT((world->robot(uav).pose.position - target).head<2>().norm(), 0.2);
    EXPECT_NEAR(world->robot(uav).pose.position.z(), 1.5, 1e-6); // back at cruise altitude
  };
  const double odometer_before = world->robot(uav).odometer;
  fly(area);
  EXPECT_NEAR(world->robot(uav).odometer - odometer_before, estimate.length, 0.02 * estimate.length);
  fly(base);
  EXPECT_TRUE(seen);
  EXPECT_GT(over_shelf, 2.2);

  world->command(uav, make_command(MotionKind::land, Vec3::Zero()));
  run_until_done(*world, uav, 30.0);
  const RobotState& state = world->robot(uav);
  EXPECT_EQ(state.motion.phase, MotionPhase::succeeded);
  EXPECT_FALSE(state.airborne);
  EXPECT_LT((state.pose.position - base).norm(), 0.2);
  EXPECT_EQ(world->contacts().robot_world, 0u);
  // Airborne from the first moment of take-off to the landing.
  EXPECT_NEAR(state.airborne_time, world->time(), 0.051);
}

TEST(BulletWorld, QuadrotorClimbsOverAnotherHoveringInItsWay) {
  auto world = make_bullet_world(hall_with_shelf().build());
  const RobotIndex hovering = world->add_robot("hovering", clover_body(), pose_at(3, 7.5, 0, 1.5));
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(1, 7.5));
  EXPECT_TRUE(world->robot(hovering).airborne);
  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, 1.5)));
  run_until_done(*world, uav, 30.0);
  world->command(uav, make_command(MotionKind::fly_to, Vec3(4.0, 7.5, 0)));
  double over = 0.0;
  while (world->robot(uav).motion.phase == MotionPhase::active && world->time() < 60.0) {
    world->step(0.05);
    const Vec3& p = world->robot(uav).pose.position;
    if (std::abs(p.x() - 3.0) < 0.1) over = p.z();
  }
  ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded) << world->robot(uav).motion.failure;
  EXPECT_GT(over, 1.5 + 0.2); // above the other one's body
  EXPECT_EQ(world->contacts().robot_robot, 0u);
}

TEST(BulletWorld, QuadrotorLandsOnTheSurfaceBelow) {
  auto world = make_bullet_world(hall_with_shelf().build());
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(2, 5));
  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, 3.0)));
  run_until_done(*world, uav, 30.0);
  world->command(uav, make_command(MotionKind::fly_to, Vec3(5, 5, 0)));
  run_until_done(*world, uav, 60.0);
  ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded) << world->robot(uav).motion.failure;
  world->command(uav, make_command(MotionKind::land, Vec3::Zero()));
  run_until_done(*world, uav, 30.0);
  EXPECT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded);
  EXPECT_NEAR(world->robot(uav).pose.position.z(), 2.2, 1e-3); // on the shelf's top
  EXPECT_FALSE(world->robot(uav).airborne);
}

TEST(BulletWorld, GroundRobotsRejectFlightAndLandedQuadrotorsRejectFlying) {
  auto world = make_bullet_world(two_rooms().build());
  const RobotIndex ugv = world->add_robot("ugv", rosbot_body(), pose_at(2, 2));
  const RobotIndex uav = world->add_robot("uav", clover_body(), pose_at(4, 4));
  world->command(ugv, make_command(MotionKind::take_off, Vec3(0, 0, 1)));
  EXPECT_EQ(world->robot(ugv).motion.failure.rfind("unsupported", 0), 0u);
  world->command(uav, make_command(MotionKind::fly_to, Vec3(1, 1, 0)));
  EXPECT_EQ(world->robot(uav).motion.failure.rfind("unsupported", 0), 0u);
}

TEST(BulletWorld, IsDeterministic) {
  auto run = [] {
    auto world = make_bullet_world(crossing_corridors().build());
    const RobotIndex a = world->add_robot("a", rosbot_body(), pose_at(-6, 0));
    const RobotIndex b = world->add_robot("b", pioneer_body(), pose_at(6, 0, 3.14159));
    const RobotIndex c = world->add_robot("c", rosbot_body(), pose_at(0, -6, 1.5708));
    world->command(a, make_command(MotionKind::navigate, Vec3(6, 0.3, 0)));
    world->command(b, make_command(MotionKind::navigate, Vec3(0, 6, 0)));
    world->command(c, make_command(MotionKind::navigate, Vec3(-6, 0, 0)));
    for (int i = 0; i < 1200; ++i) world->step(0.05);
    std::vector<RobotState> states;
    for (RobotIndex r : {a, b, c}) states.push_back(world->robot(r));
    return std::make_pair(states, world->contacts());
  };
  const auto first = run();
  const auto second = run();
  for (std::size_t i = 0; i < first.first.size(); ++i) {
    EXPECT_EQ(first.first[i].pose.position, second.first[i].pose.position);
    EXPECT_EQ(first.first[i].pose.yaw, second.first[i].pose.yaw);
    EXPECT_EQ(first.first[i].odometer, second.first[i].odometer);
    EXPECT_EQ(first.first[i].motion.phase, second.first[i].motion.phase);
    EXPECT_EQ(first.first[i].motion.phase, MotionPhase::succeeded) << i << ": " << first.first[i].motion.failure;
  }
  EXPECT_EQ(first.second.robot_robot, second.second.robot_robot);
  EXPECT_EQ(first.second.robot_world, second.second.robot_world);
}

TEST(BulletWorld, RunsShareOneLoadedWorldAcrossThreads) {
  const auto shared = crossing_corridors().build(); // one StaticWorld; its Bullet scene and grids are shared
  auto run = [&shared](Vec3& end, ContactCounts& contacts) {
    auto world = make_bullet_world(shared);
    const RobotIndex a = world->add_robot("a", rosbot_body(), pose_at(-6, 0));
    const RobotIndex b = world->add_robot("b", pioneer_body(), pose_at(6, 0, 3.14159));
    world->command(a, make_command(MotionKind::navigate, Vec3(6, 0, 0)));
    world->command(b, make_command(MotionKind::navigate, Vec3(0, -6, 0)));
    for (int i = 0; i < 1000; ++i) world->step(0.05);
    end = world->robot(a).pose.position + world->robot(b).pose.position;
    contacts = world->contacts();
  };
  std::vector<Vec3> ends(4);
  std::vector<ContactCounts> contacts(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back(run, std::ref(ends[i]), std::ref(contacts[i]));
  for (auto& thread : threads) thread.join();
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(ends[i], ends[0]);
    EXPECT_EQ(contacts[i].robot_robot, contacts[0].robot_robot);
  }
}

} // namespace
} // namespace hemuro::physics
