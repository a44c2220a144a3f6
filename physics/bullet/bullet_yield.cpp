// Parked robots make way (a responsive wait, as in Open-RMF). A ground robot
// with a navigate command, held up by a parked one (no active command, on the
// ground) that stands on its goal or that it found no way around, asks it to
// move. The world then drives the parked robot, on its own grid, at its own
// limits and with the path follower's guards, to the nearest free spot off the
// asker's goal region and remaining path, and parks it there again. Its motion
// status stays as it was: there is no command to report on. Without such a
// spot nothing moves, and the asker fails as stuck in time.

#include "physics/bullet/bullet_world.hpp"
#include "physics/navigation/motion_accounting.hpp"

#include <spdlog/spdlog.h>

namespace hemuro::physics::detail {
namespace {

constexpr double kGoalRegionMargin = 0.1;   // [m] beyond the sum of radii: a robot this close to another's goal stands on it
constexpr double kYieldClearance = 0.25;    // [m] beyond the sum of radii: the spot keeps this far off the asker's goal and path
constexpr double kYieldStampMargin = 0.1;   // [m] beyond the sum of radii: the spot and the way there keep this far off others
constexpr double kYieldStampRange = 12.0;   // [m] robots this close are stamped into the search for a spot
constexpr double kYieldReach = 5.0;         // [m] the farthest spot considered (either axis)
constexpr double kYieldArrival = 0.05;      // [m] this short of the spot it parks
constexpr double kYieldProgressStep = 0.05; // [m] along the path that counts as progress

} // namespace

bool BulletWorld::is_parked(std::size_t index) const {
  const BulletRobot& robot = *robots_[index];
  return robot.body.drive != DriveKind::quadrotor && !robot.state.airborne && !motion_active(robot.state) &&
         robot.evasion != BulletRobot::Evasion::yielding;
}

// Whether the robot `index` waits for is parked within its goal region.
bool BulletWorld::parked_on_goal(std::size_t index) const {
  const BulletRobot& robot = *robots_[index];
  if (robot.blocker == kNoRobot || !is_parked(robot.blocker)) return false;
  const double region = robot.footprint + robots_[robot.blocker]->footprint + kGoalRegionMargin;
  return (agents_[robot.blocker].position - robot.goal).norm() < region;
}

// Asks the parked robot `index` waits for to make way; true when it set off.
bool BulletWorld::ask_to_yield(std::size_t index) {
  BulletRobot& asker = *robots_[index];
  const std::size_t parked_index = asker.blocker;
  BulletRobot& parked = *robots_[parked_index];
  asker.last_replan = now_;
  const Vec2 here = agents_[parked_index].position;
  GridPlanner& planner = planner_near(parked, here);
  const std::vector<Vec2> way = remaining_way(asker, agents_[index].position);
  const double keep_off = asker.footprint + parked.footprint + kYieldClearance;
  auto out_of_the_way = [&](const Vec2& p) {
    return (p - asker.goal).norm() >= keep_off && distance_to_way(p, way) >= keep_off;
  };
  planner.clear_stamps();
  for (std::size_t j : robots_near(Eigen::AlignedBox2d(here, here), kYieldStampRange)) {
    const TrafficAgent& other = agents_[j];
    if (j == parked_index || !other.on_ground || (other.position - here).norm() > kYieldStampRange) continue;
    planner.stamp_disc(other.position, parked.footprint + other.radius + kYieldStampMargin);
  }
  const double escape = planner.map().clearance + planner.map().snap_distance;
  const std::optional<Cell> spot = nearest_spot(planner, here, escape, kYieldReach, out_of_the_way);
  const GridPath path = spot ? planner.plan(here, planner.map().blocked.centre(*spot)) : GridPath{};
  planner.clear_stamps();
  if (!path.found) {
    spdlog::debug("t={:.2f} {}: no place to make way for {}", now_, parked.name, asker.name);
    return false;
  }
  spdlog::debug("t={:.2f} {}: makes way for {} to ({:.2f}, {:.2f})", now_, parked.name, asker.name,
                path.points.back().x(), path.points.back().y());
  wake(parked_index);
  parked.follower.start(path.points);
  parked.goal = path.points.back();
  parked.evasion = BulletRobot::Evasion::yielding;
  parked.evading = index;
  parked.waiting = false;
  parked.blocker = kNoRobot;
  parked.best_progress = 0.0;
  parked.last_progress = now_;
  ++parked.state.displacements;
  refresh_agent(parked_index);
  return true;
}

void BulletWorld::advance_yield(std::size_t index, double h) {
  BulletRobot& robot = *robots_[index];
  if (robot.follower.length() - robot.follower.progress() < kYieldArrival) return end_yield(index);
  if (now_ - robot.last_progress > options_.stuck_timeout) {
    spdlog::debug("t={:.2f} {}: gives up making way for {}", now_, robot.name, robots_[robot.evading]->name);
    return end_yield(index);
  }
  follow_path(index, h, 1.0, false);
  if (robot.follower.progress() > robot.best_progress + kYieldProgressStep) {
    robot.best_progress = robot.follower.progress();
    robot.last_progress = now_;
  }
}

void BulletWorld::end_yield(std::size_t index) {
  BulletRobot& robot = *robots_[index];
  robot.evasion = BulletRobot::Evasion::none;
  robot.evading = kNoRobot;
  robot.follower.clear();
  robot.drive = {};
  robot.waiting = false;
  robot.blocker = kNoRobot;
  refresh_agent(index);
}

} // namespace hemuro::physics::detail
