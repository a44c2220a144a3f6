// The Bullet backend: static geometry as Bullet collision objects (meshes as
// BVH triangle meshes, floors as planes), robots as kinematic collision bodies
// moved by their controllers (bullet_ground_motion.cpp, bullet_flight.cpp).
// Each sub-step: every robot's controller in index order, then collision
// detection, then contact events.

#include "physics/bullet/bullet_world.hpp"

#include "physics/bullet/bullet_convert.hpp"
#include "physics/navigation/motion_accounting.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <mutex>
#include <cmath>
#include <stdexcept>

namespace hemuro::physics {
namespace detail {
namespace {

// Bullet's collision configurations, built once per process: each holds pools of contact manifolds and
// algorithms, empty again once the world that used it is gone.
class ConfigurationPool {
public:
  btDefaultCollisionConfiguration* take() {
    std::lock_guard lock(mutex_);
    if (free_.empty()) return new btDefaultCollisionConfiguration();
    auto configuration = std::move(free_.back());
    free_.pop_back();
    return configuration.release();
  }
  void give_back(btDefaultCollisionConfiguration* configuration) {
    std::lock_guard lock(mutex_);
    free_.emplace_back(configuration);
  }

private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<btDefaultCollisionConfiguration>> free_;
};

ConfigurationPool& configurations() {
  static ConfigurationPool* pool = new ConfigurationPool; // never destroyed: worlds may end after static destruction
  return *pool;
}

} // namespace

BulletWorld::BulletWorld(std::shared_ptr<const CompiledWorld> world, BulletOptions options)
  : compiled_(world ? std::move(world) : throw std::invalid_argument("make_bullet_world: null world")),
    world_(&compiled_->world()), options_(options), configuration_(configurations().take()),
    dispatcher_(configuration_.get()), collision_(&dispatcher_, &broadphase_, configuration_.get()),
    ground_(compiled_, GroundPlannerOptions{options.grid_resolution, options.floor_clearance, options.planning_margin}) {
  if (!(options_.max_step > 0.0)) options_.max_step = 0.05;
  collision_.setForceUpdateAllAabbs(false); // static objects sleep: their bounds never change
  scene_ = StaticScene::of(*compiled_);
  for (const StaticScene::Entry& entry : scene_->entries()) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(const_cast<btCollisionShape*>(entry.shape)); // Bullet only reads static shapes
    object->setWorldTransform(to_bt(entry.pose));
    object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
    object->setActivationState(ISLAND_SLEEPING);
    object->setUserIndex(static_cast<int>(static_objects_.size()));
    object->setUserIndex2(entry.floor ? kKindFloor : kKindStatic);
    collision_.addCollisionObject(object.get(), entry.floor ? kFloorGroup : kStaticGroup, kRobotGroup);
    static_objects_.push_back(std::move(object));
  }
}

BulletWorld::~BulletWorld() {
  // Bullet's world must not outlive the objects in it, nor see them deleted while they are.
  for (auto& robot : robots_) collision_.removeCollisionObject(robot->object.get());
  for (auto& object : static_objects_) collision_.removeCollisionObject(object.get());
}

void BulletWorld::BackToPool::operator()(btDefaultCollisionConfiguration* configuration) const {
  configurations().give_back(configuration);
}

RobotIndex BulletWorld::add_robot(const std::string& name, const BodySpec& body, const Pose& start) {
  auto robot = std::make_unique<BulletRobot>();
  robot->name = name;
  robot->body = body;
  robot->state.pose = start;
  robot->shape = make_robot_shape(body, options_.floor_clearance);
  // The model's footprint (its polygon, or its radius where the model gives one), never widened by the URDF's.
  robot->outline = body.footprint.empty() ? Footprint::circle(body.radius) : Footprint::hull(body.footprint);
  robot->footprint = robot->outline.radius;
  robot->slab_height = std::max(body.height, robot->shape.top);
  const double body_height = std::max(robot->shape.top - options_.floor_clearance, 0.01);
  robot->sweep_radius = std::max(robot->footprint, body_height / 2.0) + options_.flight_clearance;
  robot->sweep_offset = options_.floor_clearance + body_height / 2.0;

  robot->object = std::make_unique<btCollisionObject>();
  robot->object->setCollisionShape(robot->shape.shape.get());
  robot->object->setWorldTransform(to_bt(start));
  robot->object->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
  robot->object->setActivationState(DISABLE_DEACTIVATION);
  robot->object->setUserIndex(static_cast<int>(robots_.size()));
  robot->object->setUserIndex2(kKindRobot);
  collision_.addCollisionObject(robot->object.get(), kRobotGroup, kStaticGroup | kRobotGroup);

  if (body.drive == DriveKind::quadrotor) {
    const double surface = surface_below(start.position).value_or(start.position.z());
    robot->ground_z = std::min(surface, start.position.z());
    robot->state.airborne = start.position.z() > surface + kAirborneHeight;
  } else {
    robot->ground_z = start.position.z();
    ensure_map(*robot);
  }
  robots_.push_back(std::move(robot));
  agents_.emplace_back();
  refresh_agent(robots_.size() - 1);
  return robots_.size() - 1;
}

PathEstimate BulletWorld::estimate_path(RobotIndex index, const Vec3& from, const Vec3& to, bool airborne) {
  BulletRobot& robot = at(index);
  if (airborne) return estimate_flight(robot, from, to);
  ensure_map(robot);
  return ground_.estimate(robot.map, from.head<2>(), to.head<2>());
}

void BulletWorld::command(RobotIndex index, const MotionCommand& cmd) {
  BulletRobot& robot = at(index);
  const bool quadrotor = robot.body.drive == DriveKind::quadrotor;
  robot.command = cmd;
  robot.activity = Activity::none;
  robot.follower.clear();
  robot.flight.clear();
  robot.landing = false;
  robot.waiting = false;
  robot.blocker = kNoRobot;
  robot.evasion = BulletRobot::Evasion::none;
  robot.steps_aside = 0;
  wake(index);
  begin_motion(robot.state);
  refresh_agent(index);

  MotionKind kind = cmd.kind;
  if (kind == MotionKind::navigate && quadrotor) {
    if (!robot.state.airborne) return fail(robot, "unsupported: navigate on a landed quadrotor (take off first)");
    kind = MotionKind::fly_to;
  }
  switch (kind) {
  case MotionKind::navigate:
    return start_drive(index, cmd.target.head<2>());
  case MotionKind::fly_to:
    if (!quadrotor) return fail(robot, "unsupported: fly_to needs a quadrotor");
    if (!robot.state.airborne) return fail(robot, "unsupported: fly_to on a landed quadrotor (take off first)");
    return start_fly_to(robot, cmd.target.head<2>());
  case MotionKind::take_off:
    if (!quadrotor) return fail(robot, "unsupported: take_off needs a quadrotor");
    return start_take_off(robot, cmd.target.z() > 0.0 ? cmd.target.z() : robot.body.limits.cruise_altitude);
  case MotionKind::land:
    if (!quadrotor) return fail(robot, "unsupported: land needs a quadrotor");
    return start_land(robot);
  case MotionKind::hold:
    robot.activity = Activity::hold;
    return;
  }
}

void BulletWorld::step(double dt) {
  if (!(dt > 0.0)) return;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / options_.max_step - 1e-9)));
  const double h = dt / substeps;
  for (int s = 0; s < substeps; ++s) {
    now_ = time_ + h;
    for (std::size_t i = 0; i < robots_.size(); ++i)
      if (!robots_[i]->asleep) refresh_agent(i);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      BulletRobot& robot = *robots_[i];
      if (robot.asleep) {
        robot.state.motion.elapsed += h; // as account_step counts it for a robot that stands still
        continue;
      }
      const Pose before = robot.state.pose;
      advance(i, h);
      const bool moved = robot.state.pose.position != before.position || robot.state.pose.yaw != before.yaw;
      robot.still = !moved && idle(robot);
      if (moved && robot.resting) {
        robot.resting = false;
        robot.object->forceActivationState(DISABLE_DEACTIVATION);
      }
      robot.moved = moved;
    }
    collision_.performDiscreteCollisionDetection();
    count_contacts();
    // At rest in Bullet once its contacts where it stands are known (Bullet keeps them and skips the pairs of two
    // bodies at rest); asleep, not stepped at all, when it has nothing to do either.
    for (auto& robot : robots_) {
      if (!robot->moved && !robot->resting) {
        robot->resting = true;
        robot->object->forceActivationState(ISLAND_SLEEPING);
      }
      robot->asleep = robot->asleep || robot->still;
    }
    time_ = now_;
  }
}

FollowedPath BulletWorld::followed_path(RobotIndex index) const {
  const BulletRobot& robot = at(index);
  FollowedPath path;
  path.revision = robot.follower.starts() + robot.flight.starts();
  if (robot.activity == Activity::fly) {
    const auto& legs = robot.flight.waypoints();
    for (std::size_t i = robot.flight.next_waypoint(); i < legs.size(); ++i) path.points.push_back(legs[i]);
  } else if (follows_path(robot)) {
    for (const Vec2& p : robot.follower.points()) path.points.emplace_back(p.x(), p.y(), robot.ground_z);
  }
  return path;
}

RayHit BulletWorld::ray_test(const Vec3& from, const Vec3& to) const {
  RayHit hit;
  if ((to - from).norm() < 1e-12) return hit;
  btCollisionWorld::ClosestRayResultCallback callback(to_bt(from), to_bt(to));
  callback.m_collisionFilterGroup = kRobotGroup;
  callback.m_collisionFilterMask = kStaticGroup | kFloorGroup;
  collision_.rayTest(to_bt(from), to_bt(to), callback);
  if (!callback.hasHit()) return hit;
  hit.hit = true;
  hit.fraction = callback.m_closestHitFraction;
  hit.point = from + (to - from) * hit.fraction;
  hit.normal = from_bt(callback.m_hitNormalWorld).normalized();
  return hit;
}

BulletRobot& BulletWorld::at(RobotIndex robot) {
  if (robot >= robots_.size()) throw std::out_of_range("bullet world: no robot " + std::to_string(robot));
  return *robots_[robot];
}

const BulletRobot& BulletWorld::at(RobotIndex robot) const {
  if (robot >= robots_.size()) throw std::out_of_range("bullet world: no robot " + std::to_string(robot));
  return *robots_[robot];
}

void BulletWorld::wake(std::size_t index) {
  BulletRobot& robot = *robots_[index];
  robot.still = false;
  robot.asleep = false;
}

// Nothing to do until a command or a request to make way.
bool BulletWorld::idle(const BulletRobot& robot) {
  return !motion_active(robot.state) && robot.evasion != BulletRobot::Evasion::yielding && !robot.state.airborne &&
         robot.drive.linear == 0.0 && robot.drive.angular == 0.0;
}

const std::vector<std::size_t>& BulletWorld::robots_near(const Eigen::AlignedBox2d& box, double reach) const {
  traffic_.near(Eigen::AlignedBox2d(box.min() - Vec2::Constant(reach), box.max() + Vec2::Constant(reach)), near_);
  return near_;
}

void BulletWorld::refresh_agent(std::size_t i) {
  const BulletRobot& robot = *robots_[i];
  TrafficAgent& agent = agents_[i];
  agent.position = robot.state.pose.position.head<2>();
  agent.radius = robot.footprint;
  agent.on_ground = !robot.state.airborne;
  agent.has_path = follows_path(robot);
  agent.driving = agent.has_path && !robot.waiting;
  if (agent.has_path) {
    set_trail(agent, robot.follower, traffic_lookahead(robot));
  } else {
    agent.trail[0] = agent.position;
    agent.trail_size = 1;
  }
  traffic_.update(i, agent);
}

void BulletWorld::fail(BulletRobot& robot, std::string reason) {
  robot.activity = Activity::none;
  robot.drive = {};
  robot.follower.clear();
  robot.flight.clear();
  finish_motion(robot.state, MotionPhase::failed, std::move(reason));
}

void BulletWorld::succeed(BulletRobot& robot) {
  robot.activity = Activity::none;
  robot.drive = {};
  robot.follower.clear();
  robot.flight.clear();
  finish_motion(robot.state, MotionPhase::succeeded);
}

void BulletWorld::advance(std::size_t index, double h) {
  BulletRobot& robot = *robots_[index];
  const Vec3 previous = robot.state.pose.position;
  const bool was_airborne = robot.state.airborne;
  const bool commanded = motion_active(robot.state);
  const double commanded_distance = robot.state.motion.distance;
  if (commanded) {
    switch (robot.activity) {
    case Activity::drive:
      advance_drive(index, h);
      break;
    case Activity::fly:
      advance_flight(robot, h);
      break;
    case Activity::hold:
      robot.drive = brake(robot.body.drive, robot.body.limits, robot.drive, h);
      if (robot.drive.linear > 0.0) {
        Pose next = robot.state.pose;
        integrate_drive(next, robot.drive, h);
        if (move_blocker(agents_, traffic_, index, next.position.head<2>(), kGuard, near_) == kNoRobot)
          robot.state.pose = next;
      }
      if (robot.drive.linear <= 0.0) succeed(robot);
      break;
    case Activity::none:
      succeed(robot);
      break;
    }
  } else if (robot.evasion == BulletRobot::Evasion::yielding) {
    advance_yield(index, h);
  }
  account_step(robot.state, previous, was_airborne, h);
  if (!commanded) robot.state.motion.distance = commanded_distance; // moved out of the way, not under the last command
  if (enforce_timeout(robot.state, robot.command.timeout)) {
    robot.activity = Activity::none;
    robot.drive = {};
  }
  refresh_agent(index);
  robot.object->setWorldTransform(to_bt(robot.state.pose));
}

void BulletWorld::count_contacts() {
  contacts_.begin_step();
  const int manifolds = dispatcher_.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher_.getManifoldByIndexInternal(m);
    bool touching = false;
    for (int c = 0; c < manifold->getNumContacts() && !touching; ++c)
      touching = manifold->getContactPoint(c).getDistance() < 0.0f;
    if (!touching) continue;
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    if (a->getUserIndex2() != kKindRobot) std::swap(a, b);
    if (a->getUserIndex2() != kKindRobot) continue;
    if (b->getUserIndex2() == kKindRobot)
      contacts_.touch_robot_robot(a->getUserIndex(), b->getUserIndex());
    else if (b->getUserIndex2() == kKindStatic)
      contacts_.touch_robot_world(a->getUserIndex(), b->getUserIndex());
  }
  contacts_.end_step();
  for (const ContactCounter::Pair& pair : contacts_.started()) {
    const std::string& robot = robots_[pair.a]->name;
    if (pair.robot_robot)
      spdlog::debug("t={:.2f} contact: {} touches {}", now_, robot, robots_[pair.b]->name);
    else
      spdlog::debug("t={:.2f} contact: {} at ({:.2f}, {:.2f}) touches {}", now_, robot,
                    robots_[pair.a]->state.pose.position.x(), robots_[pair.a]->state.pose.position.y(),
                    world_->shapes[scene_->entries()[pair.b].shape_index].origin);
  }
}

} // namespace detail

std::unique_ptr<World> make_bullet_world(std::shared_ptr<const CompiledWorld> world, BulletOptions options) {
  return std::make_unique<detail::BulletWorld>(std::move(world), options);
}

std::unique_ptr<World> make_bullet_world(std::shared_ptr<const StaticWorld> world, BulletOptions options) {
  if (!world) throw std::invalid_argument("make_bullet_world: null StaticWorld");
  return make_bullet_world(compile_world(std::move(world)), options);
}

} // namespace hemuro::physics
