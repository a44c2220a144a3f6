// The quadrotor in the project's warehouse world.

#include "physics/world.hpp"
#include "test/physics/project_assets.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

namespace hemuro::physics {
namespace {

using test::make_command;
using test::pose_at;
using test::project_body;
using test::run_until_done;

// shelf_tall_01 stands at (4.75, -4.8): 3.9 x 0.9 m, 2.6 m high; shelf_low_01 at (4.75, -6.8), 1.2 m high.
constexpr double kTallShelfTop = 2.6;
const Eigen::AlignedBox2d kTallShelf(Eigen::Vector2d(2.8, -5.25), Eigen::Vector2d(6.7, -4.35));

TEST(WarehouseWorld, CloverFliesOverAShelfAndBackAndLandsAtItsBase) {
  const auto warehouse = test::project_world("warehouse");
  const BodySpec clover = project_body("clover");
  auto world = make_bullet_world(warehouse);
  const Vec3 base = warehouse->waypoints.at("UAVBase");
  ASSERT_NEAR((base - Vec3(5.5, -9, 0)).norm(), 0.0, 1e-9);
  const RobotIndex uav = world->add_robot("Clover", clover, pose_at(base.x(), base.y()));
  const Vec3 beyond(5.5, -3.8, 0); // between the first two tall shelves, north of shelf_tall_01

  const PathEstimate estimate = world->estimate_path(uav, base, beyond, true);
  ASSERT_TRUE(estimate.reachable) << estimate.reason;
  const double horizontal = (beyond - base).head<2>().norm();
  EXPECT_GT(estimate.length, horizontal + 2.0 * (kTallShelfTop - clover.limits.cruise_altitude));

  world->command(uav, make_command(MotionKind::take_off, Vec3(0, 0, clover.limits.cruise_altitude)));
  run_until_done(*world, uav, 30.0);
  ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded) << world->robot(uav).motion.failure;
  EXPECT_NEAR(world->robot(uav).pose.position.z(), 1.5, 1e-6);

  double lowest_over_shelf = 1e9;
  auto fly = [&](const Vec3& target) {
    world->command(uav, make_command(MotionKind::fly_to, target, 120.0));
    ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::active) << world->robot(uav).motion.failure;
    while (world->robot(uav).motion.phase == MotionPhase::active) {
      world->step(0.05);
      const Vec3& p = world->robot(uav).pose.position;
      if (kTallShelf.exteriorDistance(p.head<2>()) < clover.radius) lowest_over_shelf = std::min(lowest_over_shelf, p.z());
    }
    ASSERT_EQ(world->robot(uav).motion.phase, MotionPhase::succeeded) << world->robot(uav).motion.failure;
    EXPECT_LT((world->robot(uav).pose.position - target).head<2>().norm(), clover.limits.arrival_tolerance);
  };
  const double odometer = world->robot(uav).odometer;
  fly(beyond);
  EXPECT_NEAR(world->robot(uav).odometer - odometer, estimate.length, 0.02 * estimate.length);
  EXPECT_NEAR(world->robot(uav).pose.position.z(), 1.5, 1e-6); // back down to cruise altitude
  fly(base);
  EXPECT_GT(lowest_over_shelf, kTallShelfTop);
  EXPECT_LT(lowest_over_shelf, 1e8); // it did pass over the shelf

  world->command(uav, make_command(MotionKind::land, Vec3::Zero()));
  run_until_done(*world, uav, 30.0);
  const RobotState& state = world->robot(uav);
  ASSERT_EQ(state.motion.phase, MotionPhase::succeeded);
  EXPECT_FALSE(state.airborne);
  EXPECT_LT((state.pose.position - base).norm(), 0.2);
  EXPECT_EQ(world->contacts().robot_world, 0u);
  // Battery: the drain is per second airborne, which is the whole flight here.
  EXPECT_NEAR(state.airborne_time, world->time(), 0.051);
  const double flight_time = 2 * (1.5 / 0.5) + 2 * estimate.length / 0.8; // at least: climbs count at 0.5 m/s
  EXPECT_GT(state.airborne_time, flight_time * 0.9);
  EXPECT_LT(state.airborne_time, flight_time * 1.5);
}

TEST(WarehouseWorld, RosbotDeliversFromTheCorridorToAnAreaWithoutContacts) {
  const auto warehouse = test::project_world("warehouse");
  const BodySpec rosbot = project_body("rosbot2");
  const BodySpec clover = project_body("clover");
  auto world = make_bullet_world(warehouse);
  const Vec3 station = warehouse->waypoints.at("CStation1");
  const RobotIndex ugv = world->add_robot("Thor", rosbot, pose_at(station.x(), station.y(), 1.5708));
  world->add_robot("Clover", clover, pose_at(5.5, -9)); // parked on its base, beside the station
  double planned = 0.0;
  for (const char* stop : {"Corridor01", "Area02", "Corridor03", "CStation1"}) {
    const Vec3 goal = warehouse->waypoints.at(stop);
    const PathEstimate estimate = world->estimate_path(ugv, world->robot(ugv).pose.position, goal, false);
    ASSERT_TRUE(estimate.reachable) << stop << ": " << estimate.reason;
    planned += estimate.length;
    world->command(ugv, make_command(MotionKind::navigate, goal, 300.0));
    run_until_done(*world, ugv, 300.0);
    ASSERT_EQ(world->robot(ugv).motion.phase, MotionPhase::succeeded) << stop << ": " << world->robot(ugv).motion.failure;
  }
  EXPECT_EQ(world->contacts().robot_world, 0u);
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_NEAR(world->robot(ugv).odometer, planned, 0.04 * planned);
}

} // namespace
} // namespace hemuro::physics
