// Unit tests of the pieces the Bullet backend moves robots with: the drive
// controller, the path follower, traffic conflicts, the flight planner.

#include "physics/navigation/drive_controller.hpp"
#include "physics/navigation/flight_planner.hpp"
#include "physics/navigation/path_follower.hpp"
#include "physics/navigation/traffic.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <numbers>

namespace hemuro::physics {
namespace {

DriveLimits differential_limits() {
  DriveLimits limits;
  limits.max_speed = 0.5;
  limits.max_accel = 1.0;
  limits.max_yaw_rate = 1.5;
  return limits;
}

TEST(DriveController, DifferentialDriveRespectsItsLimits) {
  const DriveLimits limits = differential_limits();
  Pose pose;
  DriveVelocity velocity;
  double previous = 0.0;
  for (int i = 0; i < 100; ++i) {
    velocity = drive_towards(DriveKind::differential, limits, 1.0, pose, velocity, {Vec2(5, 1), 5.0}, 0.05);
    EXPECT_LE(velocity.linear, limits.max_speed + 1e-12);
    EXPECT_LE(std::abs(velocity.angular), limits.max_yaw_rate + 1e-12);
    EXPECT_LE(velocity.linear - previous, limits.max_accel * 0.05 + 1e-12);
    previous = velocity.linear;
    integrate_drive(pose, velocity, 0.05);
  }
  EXPECT_NEAR(velocity.linear, 0.5, 0.01); // at full speed, less the cosine of a small heading error
}

TEST(DriveController, TurnsInPlaceBeforeDrivingToAPointBehind) {
  const DriveLimits limits = differential_limits();
  Pose pose;
  const DriveVelocity velocity = drive_towards(DriveKind::skid_steer, limits, 1.0, pose, {}, {Vec2(-2, 0.1), 2.0}, 0.05);
  EXPECT_DOUBLE_EQ(velocity.linear, 0.0);
  EXPECT_NEAR(std::abs(velocity.angular), limits.max_yaw_rate, 1e-12);
}

TEST(DriveController, StopsAtTheStopPointWithoutOvershooting) {
  const DriveLimits limits = differential_limits();
  Pose pose;
  DriveVelocity velocity{0.5, 0.0};
  for (int i = 0; i < 200; ++i) {
    const double left = 2.0 - pose.position.x();
    velocity = drive_towards(DriveKind::differential, limits, 1.0, pose, velocity, {Vec2(3, 0), left}, 0.05);
    integrate_drive(pose, velocity, 0.05);
  }
  EXPECT_LE(pose.position.x(), 2.0 + 1e-9);
  EXPECT_GT(pose.position.x(), 1.97);
}

TEST(DriveController, IntegratesArcsExactly) {
  Pose pose;
  integrate_drive(pose, {1.0, std::numbers::pi / 2}, 1.0); // a quarter circle of radius 2/pi
  EXPECT_NEAR(pose.position.x(), 2.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(pose.position.y(), 2.0 / std::numbers::pi, 1e-12);
  EXPECT_NEAR(pose.yaw, std::numbers::pi / 2, 1e-12);
}

TEST(PathFollower, StopsAtSharpCornersAndNeverGoesBackwards) {
  PathFollower follower;
  follower.start({Vec2(0, 0), Vec2(2, 0), Vec2(2, 2)});
  EXPECT_DOUBLE_EQ(follower.length(), 4.0);
  PathGuidance guidance = follower.update(Vec2(0.5, 0.05), 0.4);
  EXPECT_NEAR(guidance.distance_to_stop, 1.5, 1e-9); // the 90 degree corner is a stop
  EXPECT_NEAR(guidance.aim.x(), 0.9, 1e-9);
  EXPECT_NEAR(guidance.remaining, 3.5, 1e-9);
  guidance = follower.update(Vec2(1.9, 0.0), 0.4);
  EXPECT_NEAR(guidance.aim.x(), 2.0, 1e-9); // the look-ahead does not pass the corner
  EXPECT_NEAR(guidance.aim.y(), 0.0, 1e-9);
  guidance = follower.update(Vec2(1.99, 0.0), 0.4);
  EXPECT_NEAR(guidance.aim.y(), 0.4, 0.02); // corner reached: on to the next leg
  guidance = follower.update(Vec2(0.0, 0.0), 0.4);
  EXPECT_GT(follower.progress(), 1.9);     // progress never decreases
}

TEST(Traffic, CrossingRobotsSeeTheConflictAndOneGivesWay) {
  PathFollower east, north;
  east.start({Vec2(-6, 0), Vec2(6, 0)});
  north.start({Vec2(0, -6), Vec2(0, 6)});
  TrafficAgent a, b;
  a.position = Vec2(-1.5, 0);
  b.position = Vec2(0, -1.5);
  a.radius = b.radius = 0.2;
  a.has_path = a.driving = b.has_path = b.driving = true;
  east.update(a.position, 0.4);
  north.update(b.position, 0.4);
  set_trail(a, east, 1.3);
  set_trail(b, north, 1.3);
  const double arc_a = conflict_arc(a, b, true, 0.15);
  const double arc_b = conflict_arc(b, a, true, 0.15);
  ASSERT_TRUE(std::isfinite(arc_a));
  EXPECT_NEAR(arc_a, arc_b, 1e-9);
  EXPECT_LT(arc_a, 1.3);
  EXPECT_NE(gives_way(0, 1, arc_a, arc_b), gives_way(1, 0, arc_b, arc_a)); // exactly one gives way
  EXPECT_TRUE(gives_way(1, 0, arc_b, arc_a));
  // Far apart, there is no conflict.
  b.position = Vec2(0, -5);
  north.update(b.position, 0.4);
  set_trail(b, north, 1.3);
  EXPECT_TRUE(std::isinf(conflict_arc(a, b, true, 0.15)));
}

TEST(Traffic, GuardStopsFootprintsFromOverlapping) {
  std::vector<TrafficAgent> agents(2);
  agents[0].position = Vec2(0, 0);
  agents[1].position = Vec2(0.5, 0);
  agents[0].radius = agents[1].radius = 0.24;
  EXPECT_EQ(move_blocker(agents, 0, Vec2(0.05, 0), 0.02), 1u); // 0.45 < 0.5: blocked
  EXPECT_EQ(move_blocker(agents, 0, Vec2(-0.05, 0), 0.02), kNoRobot); // moving away is free
  agents[1].on_ground = false; // flying over
  EXPECT_EQ(move_blocker(agents, 0, Vec2(0.05, 0), 0.02), kNoRobot);
}

TEST(Traffic, TheIndexFindsTheNeighboursAScanWouldAndOnlyThose) {
  // Robots on a 1 m lattice, some with trails: near() lists, ascending, every agent whose trail box meets
  // the box asked for, whatever cells they span, and keeps up as agents move.
  std::vector<TrafficAgent> agents;
  TrafficIndex index(2.0);
  for (int y = -5; y <= 5; ++y)
    for (int x = -5; x <= 5; ++x) {
      TrafficAgent a;
      a.position = Vec2(x * 1.3, y * 0.9);
      a.radius = 0.25;
      a.trail[0] = a.position;
      if ((x + y) % 3 == 0) {
        a.trail[1] = a.position + Vec2(1.2, -0.4);
        a.trail_size = 2;
      }
      agents.push_back(a);
      index.update(agents.size() - 1, a);
    }
  std::vector<std::size_t> near;
  const auto scan = [&](const Eigen::AlignedBox2d& box) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < agents.size(); ++i)
      if (trail_box(agents[i]).intersects(box)) out.push_back(i);
    return out;
  };
  for (const Eigen::AlignedBox2d& box : {Eigen::AlignedBox2d(Vec2(-0.3, -0.3), Vec2(0.3, 0.3)),
                                         Eigen::AlignedBox2d(Vec2(-4, 1), Vec2(2.5, 3.1)),
                                         Eigen::AlignedBox2d(Vec2(20, 20), Vec2(21, 21))}) {
    index.near(box, near);
    EXPECT_EQ(near, scan(box));
  }
  agents[60].position = agents[60].trail[0] = Vec2(15, 15);
  agents[60].trail_size = 1;
  index.update(60, agents[60]);
  const Eigen::AlignedBox2d there(Vec2(14.5, 14.5), Vec2(15.5, 15.5));
  index.near(there, near);
  EXPECT_EQ(near, std::vector<std::size_t>{60});
  index.near(Eigen::AlignedBox2d(Vec2(-6.5, -4.5), Vec2(6.5, 4.5)), near);
  EXPECT_EQ(std::count(near.begin(), near.end(), 60u), 0);
  for (std::size_t i = 0; i < agents.size(); i += 7) // the guard through the index blocks what a scan blocks
    EXPECT_EQ(move_blocker(agents, index, i, agents[i].position + Vec2(0.9, 0), 0.02, near),
              move_blocker(agents, i, agents[i].position + Vec2(0.9, 0), 0.02));
}

TEST(Traffic, CyclesOfWaitsAreFoundWhateverTheirLength) {
  // 0 -> 1 -> 0: two robots waiting for each other; 2 -> 3 -> 4 -> 2: three; 5 -> 2: a wait into that cycle.
  const std::vector<std::size_t> blocker = {1, 0, 3, 4, 2, 2, kNoRobot};
  const auto waits = [&](std::size_t i) { return blocker[i]; };
  const std::size_t n = blocker.size();
  EXPECT_EQ(wait_cycle(waits, n, 0), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(wait_cycle(waits, n, 3), (std::vector<std::size_t>{3, 4, 2}));
  EXPECT_TRUE(wait_cycle(waits, n, 5).empty()); // waits for a cycle it is not in
  EXPECT_TRUE(wait_cycle(waits, n, 6).empty());
  EXPECT_EQ(cycle_victim(wait_cycle(waits, n, 2)), 4u); // of three or more, the highest index steps aside
  EXPECT_TRUE(waits_for(waits, n, 5, 4));  // through 2 and 3
  EXPECT_FALSE(waits_for(waits, n, 2, 5)); // the cycle never leads back to 5
  EXPECT_FALSE(waits_for(waits, n, 6, 0));
  // Robot 6 about to give way to 5 would not close a cycle; 4 giving way to 5 would (5 waits for 4): refused.
  EXPECT_FALSE(waits_for(waits, n, 5, 6));
  EXPECT_TRUE(waits_for(waits, n, 5, 4));
}

// A wall 2 m high across x = 5 (y anywhere), nothing else: free unless a segment crosses it below 2 m + 0.3 m.
class WallSpace final : public FlightSpace {
public:
  double free_fraction(const Vec3& from, const Vec3& to) const override {
    const double reach = 0.3; // the sweep's radius
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const Vec3 p = from + t * (to - from);
      if (std::abs(p.x() - 5.0) < 0.05 + reach && p.z() < 2.0 + reach) return t;
    }
    return 1.0;
  }
};

TEST(FlightPlanner, ClimbsOverAWallAndComesBackDown) {
  const FlightPlan plan = plan_flight(WallSpace(), Vec3(0, 0, 1.5), Vec2(10, 0));
  ASSERT_TRUE(plan.ok) << plan.reason;
  EXPECT_GE(plan.peak, 2.3 - 1e-9);
  EXPECT_LT(plan.peak, 2.5);
  EXPECT_EQ(plan.waypoints.back(), Vec3(10, 0, 1.5));
  // Horizontal 10 m, up and down again by the climb.
  EXPECT_NEAR(plan.length, 10.0 + 2.0 * (plan.peak - 1.5), 1e-9);
  for (const Vec3& w : plan.waypoints) EXPECT_TRUE(std::abs(w.x() - 5.0) > 0.35 || w.z() >= 2.3 - 1e-9);

  const FlightPlan clear = plan_flight(WallSpace(), Vec3(0, 0, 2.5), Vec2(10, 0));
  ASSERT_TRUE(clear.ok);
  EXPECT_EQ(clear.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(clear.length, 10.0);
}

} // namespace
} // namespace hemuro::physics
