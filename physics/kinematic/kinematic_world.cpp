// The kinematic backend: no collisions, straight-line paths, a unicycle
// controller for ground robots and straight legs for a quadrotor.

#include "physics/compiled_world.hpp"
#include "physics/navigation/drive_controller.hpp"
#include "physics/navigation/ground_navigation.hpp"
#include "physics/navigation/flight_follower.hpp"
#include "physics/navigation/motion_accounting.hpp"
#include "physics/world.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::physics {
namespace {

constexpr double kMaxSubstep = 0.05;      // [s] longest integration step
constexpr double kAirborneHeight = 0.005; // [m] above the floor counts as airborne
constexpr double kDefaultFloor = 0.0;     // [m] floor height when the world has no horizontal plane

// The highest upward-facing horizontal plane at or below `z`, else z = 0.
double floor_below(const StaticWorld& world, double z) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Shape& shape : world.shapes) {
    if (shape.kind != ShapeKind::plane || shape.size.norm() < 1e-9) continue;
    const Vec3 normal = shape.size.normalized();
    if (normal.z() < 0.999) continue;
    const double height = shape.plane_offset / shape.size.norm();
    if (height <= z + 1e-6) best = std::max(best, height);
  }
  return std::isfinite(best) ? best : kDefaultFloor;
}

enum class Activity { none, drive, fly, hold };

struct KinematicRobot {
  std::string name;
  BodySpec body;
  RobotState state;
  MotionCommand command;
  Activity activity = Activity::none;
  Vec2 drive_goal = Vec2::Zero();  // navigate: world frame [m]
  Vec3 drive_start = Vec3::Zero(); // navigate: where the command found it
  std::uint64_t drives = 0;        // navigate commands so far
  DriveVelocity drive;             // last drive command
  FlightFollower flight;
  std::vector<Vec3> flight_plan;   // scratch reused by every flight command
  double floor_z = 0.0;            // [m] floor under the spawn point
  bool landing = false;            // the flight ends on the floor
};

class KinematicWorld final : public World {
public:
  explicit KinematicWorld(std::shared_ptr<const CompiledWorld> compiled)
    : compiled_(compiled ? std::move(compiled) : throw std::invalid_argument("make_kinematic_world: null world")),
      world_(compiled_->world_ptr()), navigation_(make_straight_navigation()) {}

  RobotIndex add_robot(const std::string& name, const BodySpec& body, const Pose& start) override {
    KinematicRobot robot;
    robot.name = name;
    robot.body = body;
    robot.state.pose = start;
    robot.floor_z = floor_below(*world_, start.position.z() + kAirborneHeight);
    robot.state.airborne = body.drive == DriveKind::quadrotor &&
                           start.position.z() > robot.floor_z + kAirborneHeight;
    robot.flight_plan.reserve(4);
    robots_.push_back(std::move(robot));
    return robots_.size() - 1;
  }

  std::size_t robot_count() const override { return robots_.size(); }
  const std::string& robot_name(RobotIndex robot) const override { return at(robot).name; }

  PathEstimate estimate_path(RobotIndex robot, const Vec3& from, const Vec3& to, bool airborne) override {
    at(robot);
    if (!airborne) return navigation_->estimate(navigation_->map_for(0, 0, 0), from.head<2>(), to.head<2>());
    PathEstimate estimate;
    estimate.reachable = true;
    estimate.length = (to.head<2>() - from.head<2>()).norm();
    return estimate;
  }

  void command(RobotIndex index, const MotionCommand& cmd) override {
    KinematicRobot& robot = at(index);
    const bool quadrotor = robot.body.drive == DriveKind::quadrotor;
    robot.command = cmd;
    robot.drive = {};
    robot.flight.clear();
    robot.landing = false;
    robot.activity = Activity::none;
    begin_motion(robot.state);
    robot.state.velocity = Vec3::Zero();

    const Vec3 here = robot.state.pose.position;
    MotionKind kind = cmd.kind;
    if (kind == MotionKind::navigate && quadrotor) {
      if (!robot.state.airborne) return fail(robot, "unsupported: navigate on a landed quadrotor (take off first)");
      kind = MotionKind::fly_to;
    }
    switch (kind) {
    case MotionKind::navigate:
      robot.drive_goal = navigation_->route(navigation_->map_for(0, 0, 0), here.head<2>(), cmd.target.head<2>()).points.back();
      robot.drive_start = here;
      ++robot.drives;
      robot.activity = Activity::drive;
      return;
    case MotionKind::fly_to:
      if (!quadrotor) return fail(robot, "unsupported: fly_to needs a quadrotor");
      if (!robot.state.airborne) return fail(robot, "unsupported: fly_to on a landed quadrotor (take off first)");
      return fly(robot, {Vec3(cmd.target.x(), cmd.target.y(), here.z())});
    case MotionKind::take_off: {
      if (!quadrotor) return fail(robot, "unsupported: take_off needs a quadrotor");
      const double altitude = cmd.target.z() > 0.0 ? cmd.target.z() : robot.body.limits.cruise_altitude;
      return fly(robot, {Vec3(here.x(), here.y(), robot.floor_z + altitude)});
    }
    case MotionKind::land:
      if (!quadrotor) return fail(robot, "unsupported: land needs a quadrotor");
      robot.landing = true;
      return fly(robot, {Vec3(here.x(), here.y(), robot.floor_z)});
    case MotionKind::hold:
      robot.activity = Activity::hold;
      return;
    }
  }

  void step(double dt) override {
    if (!(dt > 0.0)) return;
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt / kMaxSubstep - 1e-9)));
    const double h = dt / substeps;
    for (int i = 0; i < substeps; ++i) {
      for (KinematicRobot& robot : robots_) advance(robot, h);
      time_ += h;
    }
  }

  const RobotState& robot(RobotIndex robot) const override { return at(robot).state; }

  FollowedPath followed_path(RobotIndex index) const override {
    const KinematicRobot& robot = at(index);
    FollowedPath path;
    path.revision = robot.drives + robot.flight.starts();
    if (!motion_active(robot.state)) return path;
    if (robot.activity == Activity::drive) {
      path.points = {robot.drive_start, Vec3(robot.drive_goal.x(), robot.drive_goal.y(), robot.drive_start.z())};
    } else if (robot.activity == Activity::fly) {
      const auto& legs = robot.flight.waypoints();
      for (std::size_t i = robot.flight.next_waypoint(); i < legs.size(); ++i) path.points.push_back(legs[i]);
    }
    return path;
  }
  ContactCounts contacts() const override { return {}; }
  double time() const override { return time_; }

  RayHit ray_test(const Vec3& from, const Vec3& to) const override {
    RayHit hit;
    const double floor = floor_below(*world_, std::max(from.z(), to.z()));
    if ((from.z() - floor) * (to.z() - floor) <= 0.0 && std::abs(from.z() - to.z()) > 1e-12) {
      hit.hit = true;
      hit.fraction = (from.z() - floor) / (from.z() - to.z());
      hit.point = from + (to - from) * hit.fraction;
      hit.normal = Vec3::UnitZ();
    }
    return hit;
  }

private:
  KinematicRobot& at(RobotIndex robot) {
    if (robot >= robots_.size()) throw std::out_of_range("kinematic world: no robot " + std::to_string(robot));
    return robots_[robot];
  }
  const KinematicRobot& at(RobotIndex robot) const {
    if (robot >= robots_.size()) throw std::out_of_range("kinematic world: no robot " + std::to_string(robot));
    return robots_[robot];
  }

  static void fail(KinematicRobot& robot, std::string reason) {
    robot.activity = Activity::none;
    finish_motion(robot.state, MotionPhase::failed, std::move(reason));
  }

  static void fly(KinematicRobot& robot, std::initializer_list<Vec3> waypoints) {
    robot.flight_plan.assign(waypoints.begin(), waypoints.end());
    robot.flight.start(robot.flight_plan);
    robot.activity = Activity::fly;
  }

  void advance(KinematicRobot& robot, double h) {
    const Vec3 previous = robot.state.pose.position;
    const bool was_airborne = robot.state.airborne;
    const DriveLimits& limits = robot.body.limits;
    if (motion_active(robot.state)) {
      switch (robot.activity) {
      case Activity::drive: {
        const double left = (robot.drive_goal - robot.state.pose.position.head<2>()).norm();
        if (left >= limits.arrival_tolerance) {
          robot.drive = drive_towards(DriveKind::unicycle, limits, robot.command.speed_scale, robot.state.pose,
                                      robot.drive, {robot.drive_goal, left}, h);
          integrate_drive(robot.state.pose, robot.drive, h);
        }
        if ((robot.drive_goal - robot.state.pose.position.head<2>()).norm() < limits.arrival_tolerance) {
          robot.drive = {};
          succeed(robot);
        }
        break;
      }
      case Activity::fly: {
        const double speed = limits.max_speed * std::max(robot.command.speed_scale, 0.0);
        const bool arrived = robot.flight.advance(robot.state.pose.position, speed, limits.climb_rate, h);
        robot.state.airborne = robot.state.pose.position.z() > robot.floor_z + kAirborneHeight;
        if (arrived) {
          if (robot.landing) robot.state.airborne = false;
          succeed(robot);
        }
        break;
      }
      case Activity::hold:
      case Activity::none:
        succeed(robot);
        break;
      }
    }
    account_step(robot.state, previous, was_airborne, h);
    if (enforce_timeout(robot.state, robot.command.timeout)) robot.activity = Activity::none;
  }

  static void succeed(KinematicRobot& robot) {
    robot.activity = Activity::none;
    finish_motion(robot.state, MotionPhase::succeeded);
  }

  std::shared_ptr<const CompiledWorld> compiled_;
  std::shared_ptr<const StaticWorld> world_;
  std::unique_ptr<GroundNavigation> navigation_;
  std::vector<KinematicRobot> robots_;
  double time_ = 0.0; // [s] simulated
};

} // namespace

std::unique_ptr<World> make_kinematic_world(std::shared_ptr<const CompiledWorld> world) {
  return std::make_unique<KinematicWorld>(std::move(world));
}

std::unique_ptr<World> make_kinematic_world(std::shared_ptr<const StaticWorld> world) {
  if (!world) throw std::invalid_argument("make_kinematic_world: null StaticWorld");
  return make_kinematic_world(compile_world(std::move(world)));
}

} // namespace hemuro::physics
