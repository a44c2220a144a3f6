// The Bullet backend in the project's hospital world with the project's robots.

#include "physics/world.hpp"
#include "test/physics/project_assets.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace hemuro::physics {
namespace {

using test::make_command;
using test::pose_at;
using test::project_body;
using test::run_until_done;

class HospitalWorld : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    hospital_ = test::project_world("hospital");
    rosbot_ = project_body("rosbot2");
    p3dx_ = project_body("p3dx");
  }
  static Vec3 at(const std::string& name) { return hospital_->waypoints.at(name); }

  static inline std::shared_ptr<const StaticWorld> hospital_;
  static inline BodySpec rosbot_, p3dx_;
};

// Drives one robot from `from` to `to`; checks arrival, zero wall contacts and the odometer against the plan.
void drive_between(const std::shared_ptr<const StaticWorld>& hospital, const BodySpec& body, const Vec3& from,
                   const Vec3& to, double yaw) {
  auto world = make_bullet_world(hospital);
  const RobotIndex robot = world->add_robot("r", body, pose_at(from.x(), from.y(), yaw));
  const PathEstimate estimate = world->estimate_path(robot, from, to, false);
  ASSERT_TRUE(estimate.reachable) << estimate.reason;
  EXPECT_GE(estimate.length, (to - from).head<2>().norm() - 1e-9);
  world->command(robot, make_command(MotionKind::navigate, to));
  ASSERT_EQ(world->robot(robot).motion.phase, MotionPhase::active) << world->robot(robot).motion.failure;
  run_until_done(*world, robot, 600.0);
  const RobotState& state = world->robot(robot);
  ASSERT_EQ(state.motion.phase, MotionPhase::succeeded) << body.model << ": " << state.motion.failure;
  EXPECT_LT((state.pose.position - to).head<2>().norm(), body.limits.arrival_tolerance);
  EXPECT_EQ(world->contacts().robot_world, 0u) << body.model;
  // The odometer follows the planned path: short of it by up to the arrival tolerance, longer by the turns.
  EXPECT_NEAR(state.odometer, estimate.length, 0.03 * estimate.length + body.limits.arrival_tolerance) << body.model;
  EXPECT_LT(state.motion.elapsed, estimate.length / body.limits.max_speed * 1.3 + 10.0) << body.model;
}

TEST_F(HospitalWorld, RosbotDrivesFromRoom01ToRoom03ThroughTheDoors) {
  drive_between(hospital_, rosbot_, at("Room01"), at("Room03"), 0.0);
}

TEST_F(HospitalWorld, PioneerDrivesFromRoom02ToReception) {
  drive_between(hospital_, p3dx_, at("Room02"), at("Reception"), 1.0);
}

TEST_F(HospitalWorld, RosbotReachesTheStorageRoomFromItsStart) {
  drive_between(hospital_, rosbot_, Vec3(4, 7, 0), at("Storage02"), 0.0);
}

// A box-shaped UGV of 1.0 x 0.65 m (test/physics/fixtures/robots/box_ugv.urdf): its circumscribed circle of
// 0.60 m cannot pass the hospital's 1.2 m doors, its outline, lengthwise, can.
BodySpec box_ugv(bool as_polygon) {
  BodySpec body;
  body.model = "box_ugv";
  body.drive = DriveKind::differential;
  body.limits = {0.5, 0.8, 1.2, 0.2, 0.5, 1.5};
  body.geometry = load_urdf(test::source_dir() / "test" / "physics" / "fixtures" / "robots" / "box_ugv.urdf", {});
  body.radius = body.geometry->footprint_radius;
  body.height = body.geometry->extent.max().z();
  if (as_polygon) body.footprint = body.geometry->footprint;
  return body;
}

TEST_F(HospitalWorld, ABoxUgvDrivesThroughADoorThatItsCircumscribedCircleCannotPass) {
  EXPECT_EQ(box_ugv(true).footprint.size(), 4u); // the body's box: the wheels lie inside it
  EXPECT_NEAR(box_ugv(true).radius, std::hypot(0.5, 0.325), 1e-9);
  for (const auto& [from, to] : {std::pair{Vec3(4, 7, 0), at("Room01")}, std::pair{at("Room01"), at("Reception")}}) {
    auto circle = make_bullet_world(hospital_);
    const RobotIndex round = circle->add_robot("round", box_ugv(false), pose_at(from.x(), from.y()));
    const PathEstimate no_way = circle->estimate_path(round, from, to, false);
    EXPECT_FALSE(no_way.reachable) << "the circle passes a door of 1.2 m: " << no_way.length;
    drive_between(hospital_, box_ugv(true), from, to, 0.0); // arrives, without touching a wall
  }
}

TEST_F(HospitalWorld, UnreachableGoalFailsAtOnceWithAReason) {
  auto world = make_bullet_world(hospital_);
  const RobotIndex robot = world->add_robot("r", rosbot_, pose_at(4, 7));
  for (const Vec3& goal : {Vec3(12.5, 5, 0) /* in the outer wall */, Vec3(0, 30, 0) /* outside */}) {
    world->command(robot, make_command(MotionKind::navigate, goal, 60.0));
    EXPECT_EQ(world->robot(robot).motion.phase, MotionPhase::failed);
    EXPECT_EQ(world->robot(robot).motion.failure.rfind("unreachable: ", 0), 0u) << world->robot(robot).motion.failure;
    EXPECT_DOUBLE_EQ(world->robot(robot).motion.elapsed, 0.0);
    const PathEstimate estimate = world->estimate_path(robot, Vec3(4, 7, 0), goal, false);
    EXPECT_FALSE(estimate.reachable);
    EXPECT_FALSE(estimate.reason.empty());
  }
}

struct Pass {
  double min_gap = 1e9; // [m] least centre distance less the sum of radii
  bool all_arrived = false;
};

Pass run_robots(World& world, const std::vector<RobotIndex>& robots, const std::vector<double>& radii, double limit) {
  Pass pass;
  while (world.time() < limit) {
    world.step(0.05);
    for (std::size_t a = 0; a < robots.size(); ++a)
      for (std::size_t b = a + 1; b < robots.size(); ++b)
        pass.min_gap = std::min(pass.min_gap, (world.robot(robots[a]).pose.position - world.robot(robots[b]).pose.position)
                                                  .head<2>()
                                                  .norm() -
                                                radii[a] - radii[b]);
    if (std::none_of(robots.begin(), robots.end(),
                     [&](RobotIndex r) { return world.robot(r).motion.phase == MotionPhase::active; }))
      break;
  }
  pass.all_arrived = std::all_of(robots.begin(), robots.end(),
                                 [&](RobotIndex r) { return world.robot(r).motion.phase == MotionPhase::succeeded; });
  return pass;
}

TEST_F(HospitalWorld, TwoRobotsHeadOnInTheCorridorPassAndArrive) {
  auto world = make_bullet_world(hospital_);
  const RobotIndex thor = world->add_robot("Thor", rosbot_, pose_at(4, 7, 3.14159));
  const RobotIndex zeus = world->add_robot("Zeus", p3dx_, pose_at(-4, 7, 0.0));
  world->command(thor, make_command(MotionKind::navigate, Vec3(-8, 7, 0)));
  world->command(zeus, make_command(MotionKind::navigate, Vec3(8, 7, 0)));
  const Pass pass = run_robots(*world, {thor, zeus}, {rosbot_.radius, p3dx_.radius}, 300.0);
  EXPECT_TRUE(pass.all_arrived) << world->robot(thor).motion.failure << " / " << world->robot(zeus).motion.failure;
  EXPECT_GT(pass.min_gap, 0.0);
  EXPECT_LT(pass.min_gap, 0.5); // they did pass each other
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST_F(HospitalWorld, TwoRobotsCrossingDoNotPassThroughEachOther) {
  auto world = make_bullet_world(hospital_);
  // One along the corridor, one from the reception up into the big room: their paths cross at about (0, 7).
  const RobotIndex athena = world->add_robot("Athena", p3dx_, pose_at(-3, 7, 0.0));
  const RobotIndex thor = world->add_robot("Thor", rosbot_, pose_at(0, 2.6, 1.5708));
  world->command(athena, make_command(MotionKind::navigate, Vec3(5, 7, 0)));
  world->command(thor, make_command(MotionKind::navigate, at("BigRoom02")));
  const Pass pass = run_robots(*world, {athena, thor}, {p3dx_.radius, rosbot_.radius}, 300.0);
  EXPECT_TRUE(pass.all_arrived) << world->robot(athena).motion.failure << " / " << world->robot(thor).motion.failure;
  EXPECT_GT(pass.min_gap, 0.0);
  EXPECT_LT(pass.min_gap, 0.5); // they did meet at the crossing
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST_F(HospitalWorld, FourRobotsOnMissionRoutesAllArriveWithoutContacts) {
  auto world = make_bullet_world(hospital_);
  const RobotIndex thor = world->add_robot("Thor", rosbot_, pose_at(4, 7));
  const RobotIndex afrodite = world->add_robot("Afrodite", p3dx_, pose_at(-2, 7));
  const RobotIndex zeus = world->add_robot("Zeus", rosbot_, pose_at(-4, 7));
  const RobotIndex athena = world->add_robot("Athena", p3dx_, pose_at(2, 7));
  world->command(thor, make_command(MotionKind::navigate, at("Room03")));
  world->command(afrodite, make_command(MotionKind::navigate, at("Room01")));
  world->command(zeus, make_command(MotionKind::navigate, at("Storage01")));
  world->command(athena, make_command(MotionKind::navigate, at("Storage02")));
  const Pass pass = run_robots(*world, {thor, afrodite, zeus, athena},
                               {rosbot_.radius, p3dx_.radius, rosbot_.radius, p3dx_.radius}, 400.0);
  for (RobotIndex r : {thor, afrodite, zeus, athena})
    EXPECT_EQ(world->robot(r).motion.phase, MotionPhase::succeeded) << world->robot_name(r) << ": " << world->robot(r).motion.failure;
  EXPECT_GT(pass.min_gap, 0.0);
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

// The thesis's unsolved case, a robot resting at the goal of another: Thor parked at Reception (just
// placed there, or after a delivery there), Afrodite sent to Reception from the corridor. Thor makes
// way once, Afrodite arrives, nothing touches, and Thor's status tells its owner nothing new.
void parked_at_reception_makes_way(const std::shared_ptr<const StaticWorld>& hospital, const BodySpec& rosbot,
                                   const BodySpec& p3dx, bool delivered_there) {
  auto world = make_bullet_world(hospital);
  const Vec3 reception = hospital->waypoints.at("Reception");
  const RobotIndex thor = world->add_robot("Thor", rosbot, delivered_there ? pose_at(0, 3.5, -1.5708)
                                                                          : pose_at(reception.x(), reception.y()));
  const RobotIndex afrodite = world->add_robot("Afrodite", p3dx, pose_at(-2, 7, 0.0));
  if (delivered_there) {
    world->command(thor, make_command(MotionKind::navigate, reception));
    run_until_done(*world, thor, 60.0);
    ASSERT_EQ(world->robot(thor).motion.phase, MotionPhase::succeeded) << world->robot(thor).motion.failure;
  }
  const MotionStatus before = world->robot(thor).motion;
  const double odometer_before = world->robot(thor).odometer;

  world->command(afrodite, make_command(MotionKind::navigate, reception));
  const Pass pass = run_robots(*world, {afrodite, thor}, {p3dx.radius, rosbot.radius}, world->time() + 120.0);
  const RobotState& arrived = world->robot(afrodite);
  ASSERT_EQ(arrived.motion.phase, MotionPhase::succeeded) << arrived.motion.failure;
  EXPECT_LT((arrived.pose.position - reception).head<2>().norm(), p3dx.limits.arrival_tolerance);
  EXPECT_GT(pass.min_gap, 0.0);

  for (int i = 0; i < 200; ++i) world->step(0.05); // Thor has parked where it made way
  const RobotState& parked = world->robot(thor);
  EXPECT_GE((parked.pose.position - reception).head<2>().norm(), rosbot.radius + p3dx.radius);
  EXPECT_EQ(parked.displacements, 1u);
  EXPECT_GT(parked.odometer, odometer_before);
  EXPECT_LT(parked.velocity.norm(), 1e-9);
  EXPECT_EQ(parked.motion.phase, before.phase);
  EXPECT_EQ(parked.motion.failure, before.failure);
  EXPECT_DOUBLE_EQ(parked.motion.distance, before.distance); // none of it under its last command
  EXPECT_EQ(world->contacts().robot_robot, 0u);
  EXPECT_EQ(world->contacts().robot_world, 0u);
}

TEST_F(HospitalWorld, RobotParkedAtTheGoalMakesWayAndTheOtherArrives) {
  parked_at_reception_makes_way(hospital_, rosbot_, p3dx_, false);
}

TEST_F(HospitalWorld, RobotThatDeliveredToTheGoalMakesWayAndTheOtherArrives) {
  parked_at_reception_makes_way(hospital_, rosbot_, p3dx_, true);
}

} // namespace
} // namespace hemuro::physics
