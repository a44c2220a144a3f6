// Ground robots in the Bullet backend: a path on the robot's grid, followed by
// the drive controller; traffic decides where it must stop for other robots;
// a robot that waits in vain replans around the robots standing in its way or
// asks a parked one to make way (bullet_yield.cpp), and of two robots waiting
// for each other one steps aside. A guard never lets two footprints overlap.
// See physics/traffic.hpp for who gives way.

#include "physics/bullet/bullet_convert.hpp"
#include "physics/bullet/bullet_world.hpp"
#include "physics/navigation/motion_accounting.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace hemuro::physics::detail {
namespace {

constexpr double kLookahead = 0.4;          // [m] pure-pursuit look-ahead
constexpr double kTrafficLookahead = 1.2;   // [m] watched ahead for other robots, plus the stopping distance
constexpr double kYieldSafety = 0.15;       // [m] beyond the sum of radii: a robot giving way keeps this far off the other's trail
constexpr double kObstacleSafety = 0.05;    // [m] beyond the sum of radii: a standing robot closer to the trail is in the way
constexpr double kStampMargin = 0.25;       // [m] beyond the sum of radii: a replan keeps this far from a robot
constexpr double kTightStampMargin = 0.05;  // [m] a second replan squeezes past this close
constexpr double kStampRange = 6.0;         // [m] stationary robots this close are stamped into a replan
constexpr double kStopShort = 0.05;         // [m] a robot giving way stops this far before the conflict
constexpr double kParkedReplanWait = 0.5;   // [s] before replanning around a robot without a path
constexpr double kYieldReplanWait = 4.0;    // [s] before replanning around any stationary robot
constexpr double kReplanInterval = 2.0;     // [s] between two replans of one robot
constexpr double kProgressStep = 0.05;      // [m] along the path that counts as progress
constexpr double kPathEnd = 0.05;           // [m] this short of its path's end a robot is at it
constexpr double kFreshProgress = 2.0;      // [s] a robot that progressed this recently moves: who waits for it is not stuck
constexpr double kEvadeClearance = 0.3;     // [m] beyond the sum of radii: a spot stepped aside to is this far off the other's path
constexpr double kEvadeReach = 4.0;         // [m] the farthest spot considered for stepping aside (either axis)
constexpr double kEvadeHold = 4.0;          // [s] held on the spot before heading for the goal again
constexpr double kGeometryCheckRange = 0.1; // [m] beyond the footprint: closer to geometry, a move is checked for touching it
constexpr double kOpenWindow = 10.0;        // [m] each way: on a map with nothing to avoid, the cells replans and steps aside use
constexpr double kOpenWindowInset = 1.0;    // [m] a replan there heads for the goal, or for where its line leaves the window this far in

} // namespace

bool follows_path(const BulletRobot& robot) {
  if (robot.follower.empty()) return false;
  if (robot.evasion == BulletRobot::Evasion::yielding) return true;
  return robot.activity == Activity::drive && motion_active(robot.state);
}

std::vector<Vec2> remaining_way(const BulletRobot& robot, const Vec2& position) {
  std::vector<Vec2> way{position};
  if (!robot.follower.empty()) {
    const auto& points = robot.follower.points();
    for (std::size_t i = robot.follower.segment() + 1; i < points.size(); ++i) way.push_back(points[i]);
  }
  return way;
}

double distance_to_way(const Vec2& point, const std::vector<Vec2>& way) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < way.size(); ++i) {
    const Vec2 a = way[i];
    const Vec2 b = i + 1 < way.size() ? way[i + 1] : way[i];
    const Vec2 ab = b - a;
    const double t = ab.squaredNorm() > 1e-12 ? std::clamp((point - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - point).norm());
  }
  return best;
}

std::optional<Cell> nearest_spot(const GridPlanner& planner, const Vec2& from, double escape, double reach,
                                 const std::function<bool(const Vec2&)>& accept) {
  const OccupancyGrid& grid = planner.map().blocked;
  const Cell start = grid.cell_of(from);
  const int cells = static_cast<int>(reach / grid.resolution());
  const int side = 2 * cells + 1;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(side) * side, 0);
  std::vector<Cell> queue{start};
  seen[static_cast<std::size_t>(cells) * side + cells] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell cell = queue[head];
    if (head > 0 && !planner.blocked(cell) && accept(grid.centre(cell))) return cell;
    for (const Cell& step : {Cell(1, 0), Cell(-1, 0), Cell(0, 1), Cell(0, -1)}) {
      const Cell next = cell + step;
      const Cell local = next - start + Cell(cells, cells);
      if (local.x() < 0 || local.y() < 0 || local.x() >= side || local.y() >= side) continue;
      std::uint8_t& mark = seen[static_cast<std::size_t>(local.y()) * side + local.x()];
      if (mark || (planner.blocked(next) && (grid.centre(next) - from).norm() > escape)) continue;
      mark = 1;
      queue.push_back(next);
    }
  }
  return std::nullopt;
}

void BulletWorld::ensure_map(BulletRobot& robot) {
  if (robot.has_map) return;
  robot.map = ground_.map_for(robot.outline, robot.slab_height, robot.ground_z);
  robot.has_map = true;
}

GridPlanner& BulletWorld::planner_near(const BulletRobot& robot, const Vec2& centre) {
  if (ground_.has_obstacles(robot.map)) return ground_.planner(robot.map);
  return ground_.open_planner(robot.map, centre, kOpenWindow);
}

void BulletWorld::start_drive(std::size_t index, const Vec2& goal) {
  BulletRobot& robot = *robots_[index];
  ensure_map(robot);
  const GridPath path = ground_.route(robot.map, robot.state.pose.position.head<2>(), goal);
  if (!path.found) return fail(robot, "unreachable: " + path.reason);
  robot.goal = goal;
  robot.follower.start(path.points);
  robot.activity = Activity::drive;
  robot.best_progress = 0.0;
  robot.last_progress = time_;
  robot.last_replan = -1e9;
  refresh_agent(index);
}

bool BulletWorld::would_touch_geometry(BulletRobot& robot, const Pose& next) {
  // The grid says whether it is near enough to check; Bullet says whether it would touch.
  if (!ground_.has_obstacles(robot.map)) return false;
  const GroundMap& map = ground_.map(robot.map);
  const OccupancyGrid& grid = *map.obstacles;
  const Cell cell = grid.cell_of(next.position.head<2>());
  if (grid.contains(cell) && (*map.distance)[grid.index(cell)] > robot.footprint + kGeometryCheckRange) return false;
  if (touches_geometry(robot, robot.state.pose)) return false; // already touching: let it move out
  return touches_geometry(robot, next);
}

bool BulletWorld::touches_geometry(BulletRobot& robot, const Pose& pose) {
  struct Touch : btCollisionWorld::ContactResultCallback {
    bool touching = false;
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      if (point.getDistance() < 0) touching = true;
      return 0;
    }
  } touch;
  touch.m_collisionFilterGroup = kRobotGroup;
  touch.m_collisionFilterMask = kStaticGroup;
  const btTransform current = robot.object->getWorldTransform();
  robot.object->setWorldTransform(to_bt(pose));
  collision_.contactTest(robot.object.get(), touch);
  robot.object->setWorldTransform(current);
  return touch.touching;
}

double BulletWorld::traffic_lookahead(const BulletRobot& robot) const {
  const double accel = robot.body.limits.max_accel > 0.0 ? robot.body.limits.max_accel : 1e9;
  const double speed = robot.drive.linear;
  return kTrafficLookahead + speed * speed / (2.0 * accel);
}

// Replans `index` around the robots standing near it; true when it found a path.
bool BulletWorld::replan_around(std::size_t index) {
  return replan_around(index, kStampMargin) || replan_around(index, kTightStampMargin);
}

bool BulletWorld::replan_around(std::size_t index, double margin) {
  BulletRobot& robot = *robots_[index];
  robot.last_replan = now_;
  const Vec2 here = robot.state.pose.position.head<2>();
  GridPlanner& planner = planner_near(robot, here);
  const double cell = planner.map().blocked.resolution();
  planner.clear_stamps();
  for (std::size_t j : robots_near(Eigen::AlignedBox2d(here, here), kStampRange)) {
    const TrafficAgent& other = agents_[j];
    if (j == index || !other.on_ground || (other.driving && j != robot.blocker)) continue;
    const double distance = (other.position - here).norm();
    if (distance > kStampRange) continue;
    planner.stamp_disc(other.position, std::min(robot.footprint + other.radius + margin, distance - cell));
  }
  // In an open window, towards the goal as far as the window reaches; straight on from there.
  Vec2 target = robot.goal;
  const bool open = !ground_.has_obstacles(robot.map);
  if (open) {
    const Vec2 centre = here, reach = Vec2::Constant(kOpenWindow - kOpenWindowInset);
    const Vec2 way = robot.goal - centre;
    const double scale = std::min(1.0, std::min(reach.x() / std::max(std::abs(way.x()), 1e-9),
                                                reach.y() / std::max(std::abs(way.y()), 1e-9)));
    target = centre + way * scale;
  }
  GridPath path = planner.plan(here, target);
  planner.clear_stamps();
  if (path.found && target != robot.goal) {
    path.points.push_back(robot.goal);
    path.length = polyline_length(path.points);
  }
  const std::string& blocker = robot.blocker != kNoRobot ? robots_[robot.blocker]->name : robot.name;
  if (!path.found) {
    spdlog::debug("t={:.2f} {}: no way around {} ({})", now_, robot.name, blocker, path.reason);
    return false;
  }
  if (robot.blocker != kNoRobot && !keeps_clear(index, robot.blocker, path.points)) {
    spdlog::debug("t={:.2f} {}: the way around {} passes too close", now_, robot.name, blocker);
    return false;
  }
  spdlog::debug("t={:.2f} {}: replanned around {} ({:.2f} m)", now_, robot.name, blocker, path.length);
  robot.follower.start(path.points);
  robot.best_progress = 0.0;
  robot.waiting = false;
  robot.blocker = kNoRobot;
  robot.evasion = BulletRobot::Evasion::none;
  refresh_agent(index);
  return true;
}

// Whether following `points` keeps `index` out of the way of robot `other` where it stands.
bool BulletWorld::keeps_clear(std::size_t index, std::size_t other, const std::vector<Vec2>& points) const {
  TrafficAgent probe = agents_[index];
  probe.trail_size = 1;
  for (std::size_t i = 0; i < points.size() && probe.trail_size < kTrailCapacity; ++i)
    if ((points[i] - probe.trail[probe.trail_size - 1]).norm() > 1e-9) probe.trail[probe.trail_size++] = points[i];
  return !std::isfinite(conflict_arc(probe, agents_[other], false, kObstacleSafety));
}

// Robots waiting for each other in a cycle (index -> its blocker -> ... -> index): one steps aside to a
// free spot off the way of the one it waits for. Of two, the one whose goal the other stands on, else the
// one that stepped aside less often, else the higher index; of more, traffic.hpp's cycle_victim.
bool BulletWorld::should_evade(std::size_t index) const {
  const BulletRobot& robot = *robots_[index];
  const std::vector<std::size_t> cycle = wait_cycle(waits(), robots_.size(), index);
  if (cycle.empty()) return false;
  if (cycle.size() > 2) {
    spdlog::debug("t={:.2f} {}: waits in a cycle of {} robots", now_, robot.name, cycle.size());
    return index == cycle_victim(cycle);
  }
  const BulletRobot& other = *robots_[robot.blocker];
  const double apart = robot.footprint + other.footprint + robot.body.limits.arrival_tolerance;
  const bool my_goal_taken = (agents_[robot.blocker].position - robot.goal).norm() < apart;
  const bool their_goal_taken = agents_[robot.blocker].has_path && (agents_[index].position - other.goal).norm() < apart;
  if (my_goal_taken != their_goal_taken) return my_goal_taken;
  // Else the one that stepped aside less often (a step that did not end the wait is the other's turn next), then
  // the higher index.
  if (robot.steps_aside != other.steps_aside) return robot.steps_aside < other.steps_aside;
  return index > robot.blocker;
}

bool BulletWorld::evade(std::size_t index) {
  BulletRobot& robot = *robots_[index];
  const std::size_t blocker_index = robot.blocker;
  const BulletRobot& other = *robots_[blocker_index];
  const Vec2 here = agents_[index].position;
  GridPlanner& planner = planner_near(robot, here);
  const Vec2 there = agents_[blocker_index].position;
  const double keep_off = robot.footprint + other.footprint + kEvadeClearance;
  const std::vector<Vec2> way = remaining_way(other, there);
  // The other robot is stamped in; a path from a start inside its stamp leaves by the nearest free cell, away from it.
  planner.clear_stamps();
  planner.stamp_disc(there, robot.footprint + other.footprint + kTightStampMargin);
  const double escape = planner.map().clearance + planner.map().snap_distance;
  const std::optional<Cell> spot = nearest_spot(planner, here, escape, kEvadeReach,
                                                [&](const Vec2& p) { return distance_to_way(p, way) >= keep_off; });
  robot.last_replan = now_;
  if (!spot) {
    planner.clear_stamps();
    return false;
  }
  const GridPath path = planner.plan(here, planner.map().blocked.centre(*spot));
  planner.clear_stamps();
  if (!path.found) return false;
  spdlog::debug("t={:.2f} {}: steps aside for {} to ({:.2f}, {:.2f})", now_, robot.name, other.name,
                path.points.back().x(), path.points.back().y());
  robot.follower.start(path.points);
  robot.best_progress = 0.0;
  robot.waiting = false;
  robot.blocker = kNoRobot;
  robot.evasion = BulletRobot::Evasion::moving;
  robot.evading = blocker_index;
  ++robot.steps_aside;
  refresh_agent(index);
  return true;
}

// The arc along `index`'s trail before which it must stop for another robot, and that robot.
std::pair<double, std::size_t> BulletWorld::traffic_stop(std::size_t index) const {
  std::pair<double, std::size_t> stop{std::numeric_limits<double>::infinity(), kNoRobot};
  const TrafficAgent& me = agents_[index];
  const BulletRobot& robot = *robots_[index];
  // Only robots whose trails come within the larger safety of this one's can conflict with it.
  for (std::size_t j : robots_near(trail_box(me), std::max(kYieldSafety, kObstacleSafety))) {
    if (j == index || !agents_[j].on_ground) continue;
    const bool stepping_aside =
      robot.evasion == BulletRobot::Evasion::moving || robot.evasion == BulletRobot::Evasion::yielding;
    if (stepping_aside && j == robot.evading) continue;
    const TrafficAgent& other = agents_[j];
    double arc = 0.0;
    if (other.driving) {
      arc = conflict_arc(me, other, true, kYieldSafety);
      if (!std::isfinite(arc) || arc >= stop.first) continue;
      const bool already_giving_way = robot.waiting && robot.blocker == j;
      if (!already_giving_way && !gives_way(index, j, arc, conflict_arc(other, me, me.has_path, kYieldSafety)))
        continue;
      // Never a wait that closes a cycle: whoever `j` waits for, directly or not, does not wait for `j`.
      if (!already_giving_way && waits_for(waits(), robots_.size(), j, index)) continue;
    } else {
      arc = conflict_arc(me, other, false, kObstacleSafety);
      if (!std::isfinite(arc) || arc >= stop.first) continue;
    }
    stop = {arc, j};
  }
  return stop;
}

// Whether `index` waits, directly or through others, for a robot that progressed along its way of late.
bool BulletWorld::waits_on_progress(std::size_t index) const {
  std::size_t at = index;
  for (std::size_t hops = 0; hops <= robots_.size(); ++hops) {
    const BulletRobot& robot = *robots_[at];
    if (!robot.waiting || robot.blocker == kNoRobot) {
      if (at == index) return false;
      return (motion_active(robot.state) || robot.evasion == BulletRobot::Evasion::yielding) &&
             now_ - robot.last_progress < kFreshProgress;
    }
    at = robot.blocker;
    if (at == index) return false; // a cycle of waits: nobody in it moves
  }
  return false;
}

// Waiting for a robot that stands in the way: replan around it when waiting will not help.
bool BulletWorld::maybe_replan(std::size_t index) {
  BulletRobot& robot = *robots_[index];
  if (now_ - robot.last_replan < kReplanInterval) return false;
  const bool yields_to_me = waits_for(waits(), robots_.size(), robot.blocker, index); // a cycle: waiting will not help
  const bool parked = !agents_[robot.blocker].has_path;
  const double waited = now_ - robot.wait_since;
  if (!(yields_to_me || (parked && waited >= kParkedReplanWait) || waited >= kYieldReplanWait)) return false;
  // A parked robot on the goal: no way around it arrives, it has to make way.
  const bool goal_taken = parked_on_goal(index);
  if (goal_taken && ask_to_yield(index)) return true;
  if (replan_around(index)) return true;
  if (!goal_taken && is_parked(robot.blocker) && ask_to_yield(index)) return true;
  return should_evade(index) && evade(index);
}

// Stepping aside: on the spot, hold a while, then head for the goal again.
bool BulletWorld::advance_evasion(std::size_t index, double h) {
  BulletRobot& robot = *robots_[index];
  if (robot.evasion == BulletRobot::Evasion::moving && robot.follower.length() - robot.follower.progress() < 0.05) {
    robot.evasion = BulletRobot::Evasion::holding;
    robot.hold_until = now_ + kEvadeHold;
    robot.follower.clear();
  }
  if (robot.evasion != BulletRobot::Evasion::holding) return false;
  if (now_ >= robot.hold_until) {
    const GridPath path = ground_.route(robot.map, agents_[index].position, robot.goal);
    if (path.found) {
      robot.follower.start(path.points);
      robot.best_progress = 0.0;
      robot.evasion = BulletRobot::Evasion::none;
      refresh_agent(index);
      return false;
    }
    robot.hold_until = now_ + kEvadeHold;
  }
  robot.drive = brake(robot.body.drive, robot.body.limits, robot.drive, h);
  Pose next = robot.state.pose;
  integrate_drive(next, robot.drive, h);
  if (move_blocker(agents_, traffic_, index, next.position.head<2>(), kGuard, near_) == kNoRobot) robot.state.pose = next;
  refresh_agent(index);
  if (now_ - robot.last_progress > options_.stuck_timeout)
    fail(robot, fmt::format("stuck: no progress for {:.0f} s at ({:.2f}, {:.2f}) after stepping aside",
                            options_.stuck_timeout, next.position.x(), next.position.y()));
  return true;
}

void BulletWorld::advance_drive(std::size_t index, double h) {
  BulletRobot& robot = *robots_[index];
  const DriveLimits& limits = robot.body.limits;
  if ((robot.goal - robot.state.pose.position.head<2>()).norm() < limits.arrival_tolerance) return succeed(robot);
  if (advance_evasion(index, h)) return;
  if (robot.follower.length() - robot.follower.progress() < kPathEnd && now_ - robot.last_replan >= kReplanInterval) {
    // At the end of a path that stopped short of the goal (a replan's, snapped off a goal another robot stood on).
    robot.last_replan = now_;
    const GridPath path = ground_.route(robot.map, robot.state.pose.position.head<2>(), robot.goal);
    if (path.found) {
      robot.follower.start(path.points);
      robot.best_progress = 0.0;
      refresh_agent(index);
    }
  }

  follow_path(index, h, robot.command.speed_scale, true);
  const Vec2 here = robot.state.pose.position.head<2>();
  if ((robot.goal - here).norm() < limits.arrival_tolerance) return succeed(robot);
  if (robot.follower.progress() > robot.best_progress + kProgressStep) {
    robot.best_progress = robot.follower.progress();
    robot.last_progress = now_;
  } else if (waits_on_progress(index)) {
    robot.last_progress = now_; // a queue that moves: not stuck
  } else if (now_ - robot.last_progress > options_.stuck_timeout) {
    std::string reason = fmt::format("stuck: no progress for {:.0f} s at ({:.2f}, {:.2f})", options_.stuck_timeout,
                                     here.x(), here.y());
    if (robot.waiting && robot.blocker != kNoRobot) reason += ", waiting for " + robots_[robot.blocker]->name;
    fail(robot, std::move(reason));
  }
}

void BulletWorld::follow_path(std::size_t index, double h, double speed_scale, bool may_replan) {
  BulletRobot& robot = *robots_[index];
  const Vec2 here = robot.state.pose.position.head<2>();
  PathGuidance guidance = robot.follower.update(here, kLookahead);
  set_trail(agents_[index], robot.follower, traffic_lookahead(robot));
  traffic_.update(index, agents_[index]);
  auto [stop_arc, blocker] = traffic_stop(index);
  if (blocker != kNoRobot) {
    if (!robot.waiting || robot.blocker != blocker) robot.wait_since = now_;
    robot.waiting = true;
    robot.blocker = blocker;
    if (may_replan && !agents_[blocker].driving && maybe_replan(index)) {
      guidance = robot.follower.update(here, kLookahead);
      std::tie(stop_arc, blocker) = traffic_stop(index);
    }
  }
  if (blocker == kNoRobot) {
    robot.waiting = false;
    robot.blocker = kNoRobot;
  }
  double distance_to_stop = guidance.distance_to_stop;
  if (blocker != kNoRobot) distance_to_stop = std::min(distance_to_stop, std::max(0.0, stop_arc - kStopShort));
  robot.drive = drive_towards(robot.body.drive, robot.body.limits, speed_scale, robot.state.pose, robot.drive,
                              {guidance.aim, distance_to_stop, true}, h);

  Pose next = robot.state.pose;
  integrate_drive(next, robot.drive, h);
  if (const std::size_t guard = move_blocker(agents_, traffic_, index, next.position.head<2>(), kGuard, near_);
      guard != kNoRobot) {
    // Held back by the guard: that is waiting too, so that replanning and stepping aside apply.
    robot.drive.linear = 0.0;
    next = robot.state.pose;
    integrate_drive(next, robot.drive, h);
    if (!robot.waiting || robot.blocker != guard) robot.wait_since = now_;
    robot.waiting = true;
    robot.blocker = guard;
    if (may_replan && !agents_[guard].driving) maybe_replan(index); // takes effect from the next step
  }
  if (would_touch_geometry(robot, next)) {
    // Off the planned path into a wall (corner cut, replanned from a tight spot): turn only, or not at all.
    robot.drive.linear = 0.0;
    next = robot.state.pose;
    integrate_drive(next, robot.drive, h);
    if (would_touch_geometry(robot, next)) next = robot.state.pose;
  }
  robot.state.pose = next;
  refresh_agent(index);
}

} // namespace hemuro::physics::detail
