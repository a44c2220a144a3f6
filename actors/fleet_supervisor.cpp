#include "actors/fleet_supervisor.hpp"

#include <deque>
#include <map>

namespace hemuro::actors {

namespace {

using restart_atom = caf::atom_constant<caf::atom("restart")>;

class Supervisor : public ActorBase<FleetSupervisor> {
public:
  Supervisor(caf::actor_config& cfg, Environment env, FleetConfig config, std::function<void(const std::string&)> owner_down)
    : ActorBase(cfg, std::move(env), ActorKind::supervisor, "Supervisor"), config_(std::move(config)),
      owner_down_(std::move(owner_down)) {}

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& d) { on_down(d); });
    set_exit_handler([this](caf::exit_msg& msg) {
      for (auto& [name, child] : children_) send_exit(child.handle, msg.reason);
      quit(msg.reason);
    });
    for (const auto& s : config_.stations) start_station(s);
    for (const auto& r : config_.robots) start_robot(r, r.initial.battery);
    for (const auto& o : config_.owners) {
      auto h = spawn_mission_owner(system(), env(), o);
      monitor(h);
      children_[o.name + "#owner"] = Child{Kind::owner, o.name, caf::actor_cast<caf::actor>(h), {}};
    }
    return {
      [this](restart_atom, const std::string& key) { restart(key); },
    };
  }

private:
  enum class Kind { robot, station, owner };
  struct Child {
    Kind kind;
    std::string name;
    caf::actor handle;
    std::deque<double> restarts;
  };

  void start_station(const StationConfig& s) {
    auto h = spawn_charging_station(system(), env(), s);
    monitor(h);
    auto& c = children_[s.name];
    c.kind = Kind::station;
    c.name = s.name;
    c.handle = caf::actor_cast<caf::actor>(h);
  }

  void start_robot(RobotAgentConfig r, double battery) {
    r.initial.battery = battery;
    auto h = spawn_robot_agent(system(), env(), r);
    monitor(h);
    auto& c = children_[r.robot.name];
    c.kind = Kind::robot;
    c.name = r.robot.name;
    c.handle = caf::actor_cast<caf::actor>(h);
  }

  void on_down(const caf::down_msg& d) {
    for (auto& [key, child] : children_) {
      if (child.handle.address() != d.source) continue;
      const std::string name = child.name;
      child.handle = nullptr;
      if (child.kind == Kind::owner) {
        say("Mission owner " + name + " went down (" + to_string(d.reason) + "); its open missions are lost");
        if (owner_down_) owner_down_(name);
        return;
      }
      if (d.reason == caf::exit_reason::user_shutdown || d.reason == caf::exit_reason::normal) return;
      child.restarts.push_back(now());
      while (!child.restarts.empty() && child.restarts.front() < now() - config_.restart_window)
        child.restarts.pop_front();
      if (static_cast<int>(child.restarts.size()) > config_.max_restarts) {
        say(name + " went down too often; leaving it down");
        return;
      }
      say(name + " went down (" + to_string(d.reason) + "); restarting it in " + std::to_string(config_.restart_delay) + " s");
      delayed_send(this, after(config_.restart_delay), restart_atom::value, key);
      return;
    }
  }

  void restart(const std::string& key) {
    auto it = children_.find(key);
    if (it == children_.end() || it->second.handle) return;
    if (it->second.kind == Kind::station) {
      for (const auto& s : config_.stations)
        if (s.name == key) start_station(s);
      return;
    }
    for (const auto& r : config_.robots) {
      if (r.robot.name != key) continue;
      request(services().directory, after(1.0), proto::LastStatus{key})
        .then(
          [this, r](const std::vector<proto::AgentStatus>& last) {
            const double battery = last.empty() ? r.initial.battery : last.front().battery;
            say("Restarting " + r.robot.name + " at " + std::to_string(battery) + " % battery");
            start_robot(r, battery);
          },
          [this, r](const caf::error&) { start_robot(r, r.initial.battery); });
    }
  }

  FleetConfig config_;
  std::function<void(const std::string&)> owner_down_;
  std::map<std::string, Child> children_;
};

} // namespace

FleetSupervisor spawn_fleet_supervisor(caf::actor_system& sys, Environment env, FleetConfig config,
                                       std::function<void(const std::string&)> on_owner_down) {
  return spawn_counted<Supervisor>(sys, std::move(env), std::move(config), std::move(on_owner_down));
}

} // namespace hemuro::actors
