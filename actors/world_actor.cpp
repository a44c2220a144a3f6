#include "actors/world_actor.hpp"

#include "history/robot_path.hpp"
#include "physics/world.hpp"
#include "planning/battery_pack.hpp"

#include <caf/atom.hpp>
#include <caf/typed_response_promise.hpp>

#include <cstdio>
#include <optional>

namespace hemuro::actors {

namespace {

using step_atom = caf::atom_constant<caf::atom("step")>;
using unstall_atom = caf::atom_constant<caf::atom("unstall")>;
using WorldActorIface =
  proto::WorldService::extend<caf::reacts_to<step_atom>, caf::reacts_to<unstall_atom, std::size_t, std::uint32_t>>;

physics::Vec3 vec(const proto::Position& p) { return {p.x, p.y, p.z}; }
proto::Position pos(const physics::Vec3& v) { return {v.x(), v.y(), v.z()}; }

physics::MotionKind motion_kind(proto::MoveKind k) {
  switch (k) {
    case proto::MoveKind::navigate: return physics::MotionKind::navigate;
    case proto::MoveKind::fly_to: return physics::MotionKind::fly_to;
    case proto::MoveKind::take_off: return physics::MotionKind::take_off;
    case proto::MoveKind::land: return physics::MotionKind::land;
  }
  return physics::MotionKind::hold;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class WorldActor : public ActorBase<WorldActorIface> {
public:
  WorldActor(caf::actor_config& cfg, Environment env, WorldActorConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::world, "World"), config_(std::move(config)),
      dt_(1.0 / config_.control_rate) {
    const std::size_t n = config_.world->robot_count();
    for (std::size_t i = 0; i < n; ++i) index_[config_.world->robot_name(i)] = i;
    robots_.resize(n);
    for (std::size_t i = 0; i < n && i < config_.batteries.size(); ++i)
      if (config_.batteries[i].model) robots_[i].battery.emplace(*config_.batteries[i].model, config_.batteries[i].level);
  }

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& d) { on_subscriber_down(d); });
    for (std::size_t i = 0; i < robots_.size(); ++i) sample(i);
    if (config_.world->live()) keep_stepping();
    return {
      [this](const proto::Attach& a) -> proto::AttachAck {
        auto i = find(a.robot_name);
        if (!i) return {false, "no robot named '" + a.robot_name + "' in this world", {}};
        Robot& r = robots_[*i];
        if (r.subscriber) demonitor(r.subscriber.address());
        r.subscriber = a.subscriber;
        monitor(r.subscriber);
        return {true, {}, update_of(*i)};
      },
      [this](const proto::PlanLegs& q) -> proto::LegPlans {
        proto::LegPlans out;
        auto i = find(q.robot_name);
        for (const auto& leg : q.legs) {
          if (!i) {
            out.legs.push_back({false, 0, "no robot named '" + q.robot_name + "'"});
            continue;
          }
          const auto est = config_.world->estimate_path(*i, vec(leg.from), vec(leg.to), leg.airborne);
          out.legs.push_back({est.reachable, est.length, est.reason});
        }
        return out;
      },
      [this](const proto::MoveCommand& cmd) -> caf::result<proto::MotionDone> {
        auto i = find(cmd.robot_name);
        if (!i) return proto::MotionDone{cmd.robot_name, false, "no robot named '" + cmd.robot_name + "'", 0, 0, {}};
        Robot& r = robots_[*i];
        if (r.pending) finish(*i, false, "replaced");
        physics::MotionCommand pc;
        pc.kind = motion_kind(cmd.kind);
        pc.target = vec(cmd.target);
        pc.speed_scale = cmd.speed_scale;
        pc.timeout = cmd.timeout;
        r.command = pc;
        r.commanded_at = now();
        // An empty robot cannot move; an empty UAV in the air can still come down.
        if (r.battery && r.battery->level() <= 0.0 && cmd.kind != proto::MoveKind::land)
          return proto::MotionDone{cmd.robot_name, false, "battery depleted: the robot cannot move", 0, 0,
                                   pos(config_.world->robot(*i).pose.position)};
        auto promise = make_response_promise<proto::MotionDone>();
        r.pending = promise;
        r.last_update = now();
        if (r.stalled) {
          config_.world->command(*i, physics::MotionCommand{});
          keep_stepping();
          return promise;
        }
        config_.world->command(*i, pc);
        trace_path(*i);
        if (!settle(*i)) keep_stepping();
        return promise;
      },
      [this](const proto::StopMotion& s) {
        auto i = find(s.robot_name);
        if (!i || !robots_[*i].pending) return;
        config_.world->command(*i, physics::MotionCommand{});
        finish(*i, false, "stopped");
      },
      [this](const proto::DrainBattery& d) {
        auto i = find(d.robot_name);
        if (!i || !robots_[*i].battery) return;
        if (robots_[*i].battery->drain(d.amount) > 0) battery_changed(*i);
      },
      [this](const proto::ChargeBattery& c) -> proto::BatteryReading {
        auto i = find(c.robot_name);
        if (!i) return {c.robot_name, 0.0, 0.0, {}};
        Robot& r = robots_[*i];
        const auto where = pos(config_.world->robot(*i).pose.position);
        if (!r.battery) return {c.robot_name, 100.0, 0.0, where};
        const double added = r.battery->charge(c.amount);
        if (added > 0) battery_changed(*i);
        return {c.robot_name, r.battery->level(), added, where};
      },
      [this](const proto::StallRobot& s) {
        auto i = find(s.robot_name);
        if (!i) return;
        Robot& r = robots_[*i];
        say(s.robot_name + " is stuck for " + fmt(s.duration) + " s");
        r.stalled = true;
        config_.world->command(*i, physics::MotionCommand{});
        delayed_send(this, after(s.duration), unstall_atom::value, *i, ++r.stalls);
        keep_stepping();
      },
      [this](unstall_atom, std::size_t i, std::uint32_t stall) {
        Robot& r = robots_[i];
        if (!r.stalled || stall != r.stalls) return;
        r.stalled = false;
        say(config_.world->robot_name(i) + " can move again");
        if (!r.pending) return;
        physics::MotionCommand resumed = r.command;
        resumed.timeout = std::max(1.0, r.command.timeout - (now() - r.commanded_at));
        config_.world->command(i, resumed);
        if (!settle(i)) keep_stepping();
      },
      [this](step_atom) { on_step(); },
    };
  }

private:
  struct Robot {
    proto::MotionSubscriber subscriber;
    std::optional<caf::typed_response_promise<proto::MotionDone>> pending;
    physics::MotionCommand command;  // the pending one, resumed after a stall
    double commanded_at = 0.0;
    bool stalled = false;
    std::uint32_t stalls = 0;
    double last_update = 0.0;
    double reported_odometer = 0.0; // [m] in the last MotionUpdate
    // Ground motion, accumulated step by step (the battery drains by it).
    double last_odometer = 0.0;     // [m] after the previous step
    bool was_airborne = false;
    bool falling = false;           // an empty UAV coming down on its own
    double driving_distance = 0.0;  // [m]
    double driving_time = 0.0;      // [s] steps in which the robot moved on the ground
    std::optional<planning::BatteryPack> battery;
    std::uint64_t traced_path = 0;  // revision of the path in the last robot_path event
    bool path_traced = false;       // whether that event had a path (not [])
  };

  std::optional<std::size_t> find(const std::string& name) const {
    auto it = index_.find(name);
    return it == index_.end() ? std::nullopt : std::optional<std::size_t>{it->second};
  }

  double level(std::size_t i) const { return robots_[i].battery ? robots_[i].battery->level() : 100.0; }

  proto::MotionUpdate update_of(std::size_t i) const {
    const auto& s = config_.world->robot(i);
    return {config_.world->robot_name(i), pos(s.pose.position), s.pose.yaw,     s.airborne, s.odometer,
            s.airborne_time,              robots_[i].driving_distance, robots_[i].driving_time, level(i), now()};
  }

  void sample(std::size_t i) {
    if (!run_context().trace_samples) return;
    const auto& s = config_.world->robot(i);
    history::Event e;
    e.kind = history::Kind::robot_sample;
    e.robot = config_.world->robot_name(i);
    e.position = pos(s.pose.position);
    e.yaw = s.pose.yaw;
    e.battery = level(i);
    trace(std::move(e));
    trace_path(i);
  }

  // A robot_path event when robot i got a new path or stopped following one.
  void trace_path(std::size_t i) {
    if (!run_context().trace_samples || !traced(run_context().trace_level, history::Kind::robot_path)) return;
    Robot& r = robots_[i];
    const physics::FollowedPath path = config_.world->followed_path(i);
    const bool follows = !path.points.empty();
    if (path.revision == r.traced_path && follows == r.path_traced) return;
    r.traced_path = path.revision;
    r.path_traced = follows;
    std::vector<planning::Position> points;
    points.reserve(path.points.size());
    double length = 0.0;
    for (std::size_t k = 0; k < path.points.size(); ++k) {
      points.push_back(pos(path.points[k]));
      if (k > 0) length += (path.points[k] - path.points[k - 1]).norm();
    }
    history::Event e;
    e.kind = history::Kind::robot_path;
    e.robot = config_.world->robot_name(i);
    e.detail = history::path_detail(points);
    e.value = length;
    trace(std::move(e));
  }

  void push_update(std::size_t i) {
    Robot& r = robots_[i];
    r.last_update = now();
    r.reported_odometer = config_.world->robot(i).odometer;
    if (r.subscriber) send(r.subscriber, update_of(i));
    sample(i);
  }

  void battery_changed(std::size_t i) { push_update(i); }

  void on_subscriber_down(const caf::down_msg& d) {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      Robot& r = robots_[i];
      if (!r.subscriber || r.subscriber.address() != d.source) continue;
      r.subscriber = nullptr;
      config_.world->command(i, physics::MotionCommand{});
      finish(i, false, "stopped: its agent went down");
    }
  }

  // Delivers the pending MotionDone of robot i, after a last MotionUpdate.
  void finish(std::size_t i, bool ok, std::string failure) {
    Robot& r = robots_[i];
    if (!r.pending) return;
    push_update(i);
    const auto& s = config_.world->robot(i);
    r.pending->deliver(proto::MotionDone{config_.world->robot_name(i), ok, std::move(failure), s.motion.distance,
                                         s.motion.elapsed, pos(s.pose.position)});
    r.pending.reset();
  }

  // Finishes robot i's motion if physics says it ended; returns whether it did.
  bool settle(std::size_t i) {
    if (robots_[i].stalled) return false;
    const auto& m = config_.world->robot(i).motion;
    if (m.phase == physics::MotionPhase::succeeded) finish(i, true, {});
    else if (m.phase == physics::MotionPhase::failed) finish(i, false, m.failure);
    else return false;
    return true;
  }

  void keep_stepping() {
    if (stepping_) return;
    stepping_ = true;
    delayed_send(this, after(dt_), step_atom{});
  }

  // Steps while any motion is pending, any robot moves (the world may move a
  // parked robot out of another's way) or flies (a hovering UAV keeps flying,
  // and its battery keeps draining, between commands).
  void on_step() {
    stepping_ = false;
    config_.world->step(dt_);
    bool active = false;
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const auto& s = config_.world->robot(i);
      Robot& r = robots_[i];
      if (!s.airborne && !r.was_airborne) {
        r.driving_distance += s.odometer - r.last_odometer;
        if (s.odometer > r.last_odometer) r.driving_time += dt_;
      }
      r.last_odometer = s.odometer;
      r.was_airborne = s.airborne;
      bool drained = false;
      if (r.battery) {
        if (const auto measured = config_.world->measured_battery(i)) drained = follow_reading(*r.battery, *measured);
        else drained = r.battery->follow({r.driving_distance, r.driving_time, s.airborne_time}) > 0;
      }
      const bool empty = r.battery && r.battery->level() <= 0.0;
      if (empty && ((drained && r.pending) || (s.airborne && !r.falling))) {
        // An empty battery stops the robot where it is (a UAV falls to the floor below, moving or hovering).
        r.falling = s.airborne;
        config_.world->command(i, physics::MotionCommand{s.airborne ? physics::MotionKind::land : physics::MotionKind::hold});
        if (r.pending) finish(i, false, "battery depleted on the way");
      }
      if (!s.airborne) r.falling = false;
      const bool pending = r.pending && !settle(i);
      const bool moved = s.odometer != r.reported_odometer;
      if (!pending && !s.airborne && !moved && s.velocity.squaredNorm() == 0.0) {
        if (drained) push_update(i);
        continue;
      }
      active = true;
      const bool came_to_rest = !pending && moved && s.velocity.squaredNorm() == 0.0;
      if (now() - r.last_update >= config_.status_period - 1e-9 || came_to_rest) push_update(i);
    }
    if (active || config_.world->live()) keep_stepping();
  }

  // A real robot's battery reading replaces the modelled level; true when the level changed.
  static bool follow_reading(planning::BatteryPack& pack, double measured) {
    const double change = measured - pack.level();
    if (change > 0) return pack.charge(change) > 0;
    return change < 0 && pack.drain(-change) > 0;
  }

  void release_handles() override {
    robots_.clear();
    index_.clear();
  }

  WorldActorConfig config_;
  double dt_;
  std::map<std::string, std::size_t> index_;
  std::vector<Robot> robots_;
  bool stepping_ = false;
};

} // namespace

proto::WorldService spawn_world_actor(caf::actor_system& sys, Environment env, WorldActorConfig config) {
  return spawn_counted<WorldActor>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
