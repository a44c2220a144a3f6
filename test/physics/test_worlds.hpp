#pragma once
// Programmatic StaticWorlds and bodies for the physics tests: a floor plane
// and axis-aligned boxes (walls, rooms with door gaps, corridors, shelves).

#include "physics/body.hpp"
#include "physics/static_world.hpp"
#include "physics/world.hpp"

#include <memory>
#include <string>

namespace hemuro::physics::test {

class WorldBuilder {
public:
  explicit WorldBuilder(std::string name = "test") { world_.name = std::move(name); }

  WorldBuilder& floor(double z = 0.0) {
    Shape plane;
    plane.kind = ShapeKind::plane;
    plane.size = Vec3::UnitZ();
    plane.plane_offset = z;
    plane.origin = "floor";
    world_.shapes.push_back(plane);
    return *this;
  }

  // An axis-aligned box from (x0, y0, z0) to (x1, y1, z1) [m].
  WorldBuilder& box(const Vec3& min, const Vec3& max, const std::string& origin = "box") {
    Shape shape;
    shape.kind = ShapeKind::box;
    shape.pose = Eigen::Isometry3d::Identity();
    shape.pose.translation() = (min + max) / 2.0;
    shape.size = max - min;
    shape.origin = origin;
    world_.shapes.push_back(shape);
    world_.extent.extend(min);
    world_.extent.extend(max);
    return *this;
  }

  // A wall of thickness t and height h along x (y fixed) or along y (x fixed).
  WorldBuilder& wall_x(double x0, double x1, double y, double t = 0.1, double h = 2.5) {
    return box(Vec3(x0, y - t / 2, 0.0), Vec3(x1, y + t / 2, h), "wall");
  }
  WorldBuilder& wall_y(double y0, double y1, double x, double t = 0.1, double h = 2.5) {
    return box(Vec3(x - t / 2, y0, 0.0), Vec3(x + t / 2, y1, h), "wall");
  }

  WorldBuilder& waypoint(const std::string& name, const Vec3& at) {
    world_.waypoints[name] = at;
    return *this;
  }

  std::shared_ptr<const StaticWorld> build() const { return std::make_shared<const StaticWorld>(world_); }

private:
  StaticWorld world_;
};

inline std::shared_ptr<const StaticWorld> empty_world() { return WorldBuilder("empty").floor().build(); }

inline BodySpec generic_robot() {
  BodySpec body;
  body.model = "generic";
  body.drive = DriveKind::unicycle;
  body.limits.max_speed = 1.0;
  body.limits.arrival_tolerance = 0.1;
  body.radius = 0.25;
  body.height = 0.3;
  return body;
}

inline BodySpec rosbot_body() {
  BodySpec body;
  body.model = "rosbot2";
  body.drive = DriveKind::skid_steer;
  body.limits.max_speed = 0.5;
  body.limits.max_accel = 1.0;
  body.limits.max_yaw_rate = 1.5;
  body.limits.arrival_tolerance = 0.1;
  body.radius = 0.2;
  body.height = 0.22;
  return body;
}

inline BodySpec pioneer_body() {
  BodySpec body;
  body.model = "pioneer3dx";
  body.drive = DriveKind::differential;
  body.limits.max_speed = 0.32;
  body.limits.max_accel = 0.5;
  body.limits.max_yaw_rate = 1.5;
  body.limits.arrival_tolerance = 0.1;
  body.radius = 0.3;
  body.height = 0.4;
  return body;
}

inline BodySpec clover_body() {
  BodySpec body;
  body.model = "clover";
  body.drive = DriveKind::quadrotor;
  body.limits.max_speed = 0.8;
  body.limits.climb_rate = 0.5;
  body.limits.arrival_tolerance = 0.2;
  body.limits.cruise_altitude = 1.5;
  body.radius = 0.2;
  body.height = 0.2;
  return body;
}

inline Pose pose_at(double x, double y, double yaw = 0.0, double z = 0.0) {
  Pose pose;
  pose.position = Vec3(x, y, z);
  pose.yaw = yaw;
  return pose;
}

inline MotionCommand make_command(MotionKind kind, const Vec3& target, double timeout = 600.0) {
  MotionCommand cmd;
  cmd.kind = kind;
  cmd.target = target;
  cmd.timeout = timeout;
  return cmd;
}

// Steps until the robot's motion is no longer active or `limit` seconds pass.
inline void run_until_done(World& world, RobotIndex robot, double limit, double dt = 0.05) {
  const double end = world.time() + limit;
  while (world.robot(robot).motion.phase == MotionPhase::active && world.time() < end) world.step(dt);
}

} // namespace hemuro::physics::test
