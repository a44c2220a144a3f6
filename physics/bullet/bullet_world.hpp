#pragma once
// The Bullet backend's run state, shared by its four source files:
//   bullet_world.cpp         scene, robots, commands, stepping, contacts, rays
//   bullet_ground_motion.cpp ground robots: path following, traffic, replanning, stepping aside
//   bullet_yield.cpp         parked ground robots moved out of the way of a navigating one
//   bullet_flight.cpp        quadrotors: take-off, flight legs over geometry, landing
// Internal: use make_bullet_world() from physics/world.hpp.

#include "physics/bullet/bullet_scene.hpp"
#include "physics/bullet/contact_counter.hpp"
#include "physics/navigation/flight_follower.hpp"
#include "physics/navigation/flight_planner.hpp"
#include "physics/navigation/ground_planner.hpp"
#include "physics/navigation/path_follower.hpp"
#include "physics/navigation/traffic.hpp"
#include "physics/world.hpp"

#include <btBulletCollisionCommon.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace hemuro::physics::detail {

// Collision filter groups.
constexpr int kStaticGroup = 1;
constexpr int kFloorGroup = 2;
constexpr int kRobotGroup = 4;
// btCollisionObject::getUserIndex2(): what the object is; getUserIndex(): its index among those.
constexpr int kKindStatic = 0;
constexpr int kKindFloor = 1;
constexpr int kKindRobot = 2;

constexpr double kAirborneHeight = 0.005; // [m] above the surface under it a robot is airborne
constexpr double kGuard = 0.02;           // [m] footprints of ground robots never come closer than this

enum class Activity { none, drive, fly, hold };

// One robot: what it is (fixed at add_robot) and what it is doing.
struct BulletRobot {
  std::string name;
  BodySpec body;
  RobotState state;
  MotionCommand command;
  Activity activity = Activity::none;

  RobotShape shape;
  std::unique_ptr<btCollisionObject> object;
  double ground_z = 0.0;    // [m] floor of a ground robot; surface under a landed quadrotor
  Footprint outline;        // what the ground planner keeps off the geometry (BodySpec::footprint, else a circle)
  double footprint = 0.0;   // [m] outline.radius: traffic keeps circles of it apart
  double slab_height = 0.0; // [m] height of the body above its floor
  GroundPlanner::MapId map = 0;
  bool has_map = false;
  bool moved = false;       // in the last step
  bool resting = false;     // at rest in Bullet (unmoved since its contacts were last found): skipped against static geometry and other resting bodies
  bool still = false;       // idle and unmoved in the last step: asleep after its contacts are found
  bool asleep = false;      // idle and at rest: not stepped

  // ground motion
  PathFollower follower;
  DriveVelocity drive;          // last velocity command
  Vec2 goal = Vec2::Zero();     // world frame [m]
  bool waiting = false;         // stopped (or stopping) for `blocker`
  double wait_since = 0.0;      // [s] simulated
  std::size_t blocker = kNoRobot;
  double last_replan = -1e9;    // [s]
  double best_progress = 0.0;   // [m] along the current path
  double last_progress = 0.0;   // [s] when it last progressed
  // Stepping aside for another robot: moving to a spot and holding there under its own command, or
  // yielding: parked (no active command), driven to a spot by the world, then parked again.
  enum class Evasion { none, moving, holding, yielding } evasion = Evasion::none;
  double hold_until = 0.0;      // [s] holding: when to head for the goal again
  std::size_t evading = kNoRobot; // the robot it steps aside for (only the guard keeps them apart meanwhile)
  std::uint32_t steps_aside = 0;  // under its current command

  // flight
  FlightFollower flight;
  Vec2 flight_target = Vec2::Zero(); // fly_to: world frame [m]
  bool landing = false;
  double next_flight_check = 0.0;    // [s]
  double sweep_radius = 0.0;         // [m] of the sphere swept for flight checks
  double sweep_offset = 0.0;         // [m] of its centre above the pose
};

// Whether a robot drives along its follower's path (a command's or a yield's), which others must keep off.
bool follows_path(const BulletRobot& robot);

// From the robot's position along the rest of its path.
std::vector<Vec2> remaining_way(const BulletRobot& robot, const Vec2& position);

// Least distance [m] from `point` to the polyline `way` (a single point when it has one).
double distance_to_way(const Vec2& point, const std::vector<Vec2>& way);

// The free cell nearest to `from` by a breadth-first search over `planner`'s grid (stamps included),
// at most `reach` away on either axis, that `accept`s its centre; the start cell itself is never
// taken. Blocked cells within `escape` of `from` may be crossed, so that a start covered by a stamp
// can be left.
std::optional<Cell> nearest_spot(const GridPlanner& planner, const Vec2& from, double escape, double reach,
                                 const std::function<bool(const Vec2&)>& accept);

// Sweeps of one robot's sphere against static geometry and the other robots.
class RobotFlightSpace final : public FlightSpace {
public:
  RobotFlightSpace(const btCollisionWorld& world, const BulletRobot& robot);
  double free_fraction(const Vec3& from, const Vec3& to) const override;

private:
  const btCollisionWorld& world_;
  const btCollisionObject* self_;
  btSphereShape sphere_;
  double offset_;
};

class BulletWorld final : public World {
public:
  BulletWorld(std::shared_ptr<const CompiledWorld> world, BulletOptions options);
  ~BulletWorld() override;

  RobotIndex add_robot(const std::string& name, const BodySpec& body, const Pose& start) override;
  std::size_t robot_count() const override { return robots_.size(); }
  const std::string& robot_name(RobotIndex robot) const override { return at(robot).name; }
  PathEstimate estimate_path(RobotIndex robot, const Vec3& from, const Vec3& to, bool airborne) override;
  void command(RobotIndex robot, const MotionCommand& cmd) override;
  void step(double dt) override;
  const RobotState& robot(RobotIndex robot) const override { return at(robot).state; }
  FollowedPath followed_path(RobotIndex robot) const override;
  ContactCounts contacts() const override { return contacts_.counts(); }
  double time() const override { return time_; }
  RayHit ray_test(const Vec3& from, const Vec3& to) const override;

  // free_space.cpp: the planner of the robot's ground map (built now if need be); null when the map holds no obstacles.
  GridPlanner* ground_planner(RobotIndex robot);

private:
  BulletRobot& at(RobotIndex robot);
  const BulletRobot& at(RobotIndex robot) const;
  void refresh_agent(std::size_t index);
  void wake(std::size_t index);
  static bool idle(const BulletRobot& robot);
  // The robots whose trails come within `reach` of `box` (ascending); valid until the next call.
  const std::vector<std::size_t>& robots_near(const Eigen::AlignedBox2d& box, double reach) const;
  void advance(std::size_t index, double h);
  void count_contacts();
  static void fail(BulletRobot& robot, std::string reason);
  static void succeed(BulletRobot& robot);

  // bullet_ground_motion.cpp
  void ensure_map(BulletRobot& robot);
  // The planner for searches around `centre`: the robot's map's, or on a map with nothing to avoid, an open window.
  GridPlanner& planner_near(const BulletRobot& robot, const Vec2& centre);
  void start_drive(std::size_t index, const Vec2& goal);
  void advance_drive(std::size_t index, double h);
  double traffic_lookahead(const BulletRobot& robot) const;
  // Whether moving to `next` would bring the robot's body into touch with static geometry.
  bool would_touch_geometry(BulletRobot& robot, const Pose& next);
  bool touches_geometry(BulletRobot& robot, const Pose& pose);
  std::pair<double, std::size_t> traffic_stop(std::size_t index) const;
  bool maybe_replan(std::size_t index);
  bool replan_around(std::size_t index);
  bool replan_around(std::size_t index, double margin);
  bool keeps_clear(std::size_t index, std::size_t other, const std::vector<Vec2>& points) const;
  bool should_evade(std::size_t index) const;
  bool waits_on_progress(std::size_t index) const;
  // Whom each robot waits for (kNoRobot: nobody), as traffic.hpp's waits_for and wait_cycle read it.
  auto waits() const {
    return [this](std::size_t i) { return robots_[i]->waiting ? robots_[i]->blocker : kNoRobot; };
  }
  bool evade(std::size_t index);
  bool advance_evasion(std::size_t index, double h);
  // One step along the follower's path: steer at the look-ahead point, stop short of other robots'
  // trails and the guard, keep off the geometry. With `may_replan`, waiting for a standing robot
  // leads to replanning around it, asking it to make way or stepping aside (maybe_replan).
  void follow_path(std::size_t index, double h, double speed_scale, bool may_replan);

  // bullet_yield.cpp
  bool is_parked(std::size_t index) const;
  bool parked_on_goal(std::size_t index) const;
  bool ask_to_yield(std::size_t index);
  void advance_yield(std::size_t index, double h);
  void end_yield(std::size_t index);

  // bullet_flight.cpp
  void start_fly_to(BulletRobot& robot, const Vec2& target);
  void start_take_off(BulletRobot& robot, double altitude);
  void start_land(BulletRobot& robot);
  void advance_flight(BulletRobot& robot, double h);
  PathEstimate estimate_flight(BulletRobot& robot, const Vec3& from, const Vec3& to);
  std::optional<double> surface_below(const Vec3& at) const;

  std::shared_ptr<const CompiledWorld> compiled_;
  const StaticWorld* world_;
  BulletOptions options_;
  std::shared_ptr<const StaticScene> scene_;
  // Bullet's collision configuration, from the process's pool and back to it (destroyed after the world below).
  struct BackToPool {
    void operator()(btDefaultCollisionConfiguration* configuration) const;
  };
  std::unique_ptr<btDefaultCollisionConfiguration, BackToPool> configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld collision_;
  std::vector<std::unique_ptr<btCollisionObject>> static_objects_;
  GroundPlanner ground_;
  ContactCounter contacts_;
  std::vector<std::unique_ptr<BulletRobot>> robots_;
  std::vector<TrafficAgent> agents_; // robots_[i] as traffic sees it
  TrafficIndex traffic_;             // agents_ by where their trails lie
  mutable std::vector<std::size_t> near_; // robots_near's answer
  std::map<std::tuple<int, long, long, long, long, long>, PathEstimate> flight_estimates_; // (robot, from, to) in mm
  double time_ = 0.0; // [s] simulated
  double now_ = 0.0;  // [s] end of the sub-step being integrated
};

} // namespace hemuro::physics::detail
