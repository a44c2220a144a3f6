#pragma once
// The run state of one simulation: robots in a StaticWorld, their motion
// commands and contacts. The actors talk to physics only through this
// interface; two backends implement it (kinematic, Bullet).
//
// Time: step(dt) advances simulated time; the caller drives it at the control
// rate. Nothing here reads the wall clock.

#include "physics/body.hpp"
#include "physics/static_world.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::physics {

using RobotIndex = std::size_t;

enum class MotionKind {
  navigate, // ground robot: plan a path to `target` (x, y) and follow it (goTo / moveBaseGoal)
  fly_to,   // airborne quadrotor: straight line to `target`, climbing over geometry in the way
  take_off, // quadrotor: climb vertically to target.z() above the floor
  land,     // quadrotor: descend vertically to the surface below
  hold      // stay where you are (used to cancel)
};

struct MotionCommand {
  MotionKind kind = MotionKind::hold;
  Vec3 target = Vec3::Zero();   // world frame [m]
  double speed_scale = 1.0;     // multiplies DriveLimits::max_speed (execution noise, slow zones)
  double timeout = 600.0;       // [s] simulated; the command fails with "timeout" past it
};

enum class MotionPhase { idle, active, succeeded, failed };

struct MotionStatus {
  MotionPhase phase = MotionPhase::idle;
  std::string failure;   // failed only: "unreachable: ...", "stuck: ...", "timeout", "collision: ..."
  double distance = 0.0; // [m] travelled under the current/last command
  double elapsed = 0.0;  // [s] since the current/last command was given
};

struct RobotState {
  Pose pose;
  Vec3 velocity = Vec3::Zero(); // world frame [m/s]
  bool airborne = false;
  double odometer = 0.0;        // [m] total distance travelled since spawn
  double airborne_time = 0.0;   // [s] total time spent airborne since spawn
  std::uint32_t displacements = 0; // times the world moved this parked robot out of another's way
  MotionStatus motion;
};

struct PathEstimate {
  bool reachable = false;
  double length = 0.0; // [m] along the planned path (straight line where no planner applies)
  std::string reason;  // unreachable only
};

// The path a robot follows now, as its backend planned it: its waypoints to the target (world frame [m]),
// empty while it holds or stands. `revision` changes whenever the robot is given a new path: a command,
// a replan around other robots, a detour out of another's way.
struct FollowedPath {
  std::uint64_t revision = 0;
  std::vector<Vec3> points;
};

struct ContactCounts {
  // Contact events: a pair of bodies that starts touching counts once, however
  // many steps it stays in contact. Robot-floor contact is not counted.
  std::uint64_t robot_world = 0;
  std::uint64_t robot_robot = 0;
};

struct RayHit {
  bool hit = false;
  double fraction = 1.0; // along from -> to
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();
};

class World {
public:
  virtual ~World() = default;

  // Adds a robot at `start` (z = floor height for a ground robot or a landed quadrotor).
  virtual RobotIndex add_robot(const std::string& name, const BodySpec& body, const Pose& start) = 0;
  virtual std::size_t robot_count() const = 0;
  virtual const std::string& robot_name(RobotIndex robot) const = 0;

  // Length of the path `robot` would take from `from` to `to`: the ground planner's
  // path for a ground robot, the flight path for an airborne one. Pure query; may cache.
  virtual PathEstimate estimate_path(RobotIndex robot, const Vec3& from, const Vec3& to, bool airborne) = 0;

  // Replaces the robot's current command; status becomes active (or failed at once).
  virtual void command(RobotIndex robot, const MotionCommand& cmd) = 0;

  // Advances every robot by dt simulated seconds, checking contacts.
  virtual void step(double dt) = 0;

  virtual const RobotState& robot(RobotIndex robot) const = 0;
  virtual FollowedPath followed_path(RobotIndex robot) const = 0;
  virtual ContactCounts contacts() const = 0;
  virtual double time() const = 0; // simulated seconds since creation

  // Scene queries against static geometry.
  virtual RayHit ray_test(const Vec3& from, const Vec3& to) const = 0;

  // Worlds of real robots (the ros backend): they change between commands, so they are stepped
  // all the time, and a robot may report its battery [%], which then replaces the modelled one.
  virtual bool live() const { return false; }
  virtual std::optional<double> measured_battery(RobotIndex) const { return std::nullopt; }
};

class CompiledWorld;

// A world without collisions: robots move kinematically on the floor plane
// (and in the air), paths are straight lines. Used for the empty world.
std::unique_ptr<World> make_kinematic_world(std::shared_ptr<const CompiledWorld> world);
std::unique_ptr<World> make_kinematic_world(std::shared_ptr<const StaticWorld> world); // compiled for this world only

// Bullet-backed world: static meshes as triangle-mesh shapes, robots as
// collision bodies built from their geometry, a grid planner for ground robots.
struct BulletOptions {
  double grid_resolution = 0.05; // [m] occupancy grid cell size
  double stuck_timeout = 20.0;   // [s] without progress before "stuck"
  double floor_clearance = 0.05; // [m] geometry lower than this above the floor is no obstacle; robot bodies ride this high
  double planning_margin = 0.05; // [m] kept between a robot's footprint and the geometry by the ground planner
  double flight_clearance = 0.25; // [m] kept between a quadrotor's body and the geometry it flies past or over
  double max_step = 0.05;        // [s] step() integrates and checks contacts in sub-steps no longer than this
};
// The compiled world's scene and grids are shared by every world made from it.
std::unique_ptr<World> make_bullet_world(std::shared_ptr<const CompiledWorld> world, BulletOptions options = {});
std::unique_ptr<World> make_bullet_world(std::shared_ptr<const StaticWorld> world, BulletOptions options = {});

// Why a robot cannot start at `start` in this world, or "" when it can: outside the
// world's geometry, or (ground robots) with its footprint overlapping geometry, as the
// Bullet backend's ground planner sees it. Builds, and so keeps in `world`, that robot's map.
std::string start_problem(const std::shared_ptr<const CompiledWorld>& world, const BodySpec& body, const Pose& start,
                          BulletOptions options = {});

} // namespace hemuro::physics
