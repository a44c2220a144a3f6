#include "actors/supervisor.hpp"

#include <caf/atom.hpp>

#include <deque>
#include <map>
#include <set>
#include <utility>

namespace hemuro::actors {

namespace {

using restart_atom = caf::atom_constant<caf::atom("restart")>;
using SupervisorIface = Supervisor::extend<caf::reacts_to<restart_atom, std::size_t, std::uint32_t>>;

bool is_shutdown(const caf::error& reason) {
  return reason == caf::exit_reason::normal || reason == caf::exit_reason::user_shutdown;
}

constexpr std::string_view permanent_prefix = "permanent fault: ";

class SupervisorActor : public ActorBase<SupervisorIface> {
public:
  SupervisorActor(caf::actor_config& cfg, Environment env, SupervisorSpec spec)
    : ActorBase(cfg, std::move(env), ActorKind::supervisor, spec.name), spec_(std::move(spec)),
      children_(spec_.children.size()) {}

  behavior_type make_behavior() override {
    // Children are linked (they end with us) and monitored: a child killed by an exit message
    // does not report back through the link, but a down message always comes.
    set_exit_handler([this](caf::exit_msg& msg) { on_exit(msg); });
    set_down_handler([this](caf::down_msg& msg) { on_down(msg); });
    for (std::size_t i = 0; i < children_.size(); ++i)
      if (!spec_.children[i].deferred && !held(i)) start(i);
    return {
      [this](const proto::InjectFault& f) { route(f); },
      [this](start_deferred_atom) {
        if (std::exchange(deferred_started_, true)) return;
        for (std::size_t i = 0; i < children_.size(); ++i)
          if (spec_.children[i].deferred && !children_[i].handle && !held(i)) start(i);
      },
      [this](release_atom) {
        for (std::size_t i = 0; i < children_.size(); ++i) {
          const ChildSpec& c = spec_.children[i];
          if (c.standby && !held(i) && !children_[i].handle && !children_[i].released &&
              (!c.deferred || deferred_started_)) {
            children_[i].released = true;
            start(i);
          }
        }
        for (std::size_t i = 0; i < children_.size(); ++i)
          if (spec_.children[i].supervisor && children_[i].handle)
            send(caf::actor_cast<Supervisor>(children_[i].handle), release_atom::value);
      },
      [this](restart_atom, std::size_t i, std::uint32_t generation) {
        if (i < children_.size() && !children_[i].handle && children_[i].generation == generation && !held(i)) start(i);
      },
    };
  }

private:
  struct Child {
    caf::actor handle;
    std::uint32_t incarnation = 0;
    std::uint32_t generation = 0;  // tells a restart timer of the current death from an old one
    bool released = false;         // a standby started on release (its later deaths restart it as usual)
  };

  bool held(std::size_t i) const {
    const auto& flag = spec_.children[i].standby;
    return flag && flag->load();
  }

  void start(std::size_t i) {
    Child& c = children_[i];
    c.handle = spec_.children[i].start(system(), c.incarnation);
    if (c.handle) {
      link_to(c.handle);
      monitor(c.handle);
    }
    if (c.incarnation > 0) trace_actor(history::Kind::actor_restarted, spec_.children[i].name, {});
    ++c.incarnation;
  }

  void on_exit(caf::exit_msg& msg) {
    for (const auto& c : children_)
      if (c.handle && c.handle.address() == msg.source) return;  // its down message does the work
    if (stopped_.count(msg.source) || departed_.erase(msg.source)) return;
    // Not a child: our own supervisor (or the run) ends us, and with us our children.
    for (auto& c : children_)
      if (c.handle) send_exit(c.handle, msg.reason);
    quit(msg.reason);
  }

  void on_down(caf::down_msg& msg) {
    if (stopped_.erase(msg.source)) return;  // all_for_one: ended by us, its restart is already arranged
    for (std::size_t i = 0; i < children_.size(); ++i) {
      Child& c = children_[i];
      if (!c.handle || c.handle.address() != msg.source) continue;
      c.handle = nullptr;
      departed_.insert(msg.source);  // its exit message, if it comes later, is no news
      const ChildSpec& spec = spec_.children[i];
      if (!spec.supervisor) trace_actor(history::Kind::actor_down, spec.name, to_string(msg.reason));
      if (is_shutdown(msg.reason) || spec.restart == Restart::temporary) return;
      if (const std::string fault = permanent_fault(msg.reason); !fault.empty()) {
        if (!spec.supervisor) say(spec.name + ": " + fault + "; a restart cannot mend it: giving up");
        return give_up(fault);
      }
      restarts_.push_back(now());
      while (!restarts_.empty() && restarts_.front() < now() - spec_.period) restarts_.pop_front();
      if (static_cast<int>(restarts_.size()) > spec_.intensity) {
        say(spec.name + " went down too often (" + std::to_string(restarts_.size()) + " restarts in " +
            std::to_string(static_cast<int>(spec_.period)) + " s); giving up");
        return give_up();
      }
      say(spec.name + " went down (" + to_string(msg.reason) + "); restarting it");
      if (spec_.strategy == Strategy::one_for_one) return schedule(i);
      for (std::size_t j = 0; j < children_.size(); ++j) {
        if (j != i && children_[j].handle) {
          stopped_.insert(children_[j].handle.address());
          send_exit(children_[j].handle, caf::exit_reason::kill);
          children_[j].handle = nullptr;
        }
        schedule(j);
      }
      return;
    }
  }

  void schedule(std::size_t i) {
    delayed_send(this, after(spec_.restart_delay), restart_atom::value, i, ++children_[i].generation);
  }

  // `fault`: a permanent fault below, passed up as it is.
  void give_up(const std::string& fault = {}) {
    for (auto& c : children_)
      if (c.handle) send_exit(c.handle, caf::exit_reason::kill);
    trace_actor(history::Kind::actor_down, spec_.name, fault.empty() ? std::string{gave_up} : std::string{permanent_prefix} + fault);
    quit(caf::make_error(caf::sec::runtime_error, fault.empty() ? std::string{gave_up} + ": " + spec_.name
                                                                : std::string{permanent_prefix} + fault));
  }

  // A fault goes to the child it names, to the child whose name prefixes it ("Thor/executor" to "Thor"),
  // or down to the child supervisors.
  void route(const proto::InjectFault& f) {
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const auto& name = spec_.children[i].name;
      const auto& handle = children_[i].handle;
      if (!handle) continue;
      if (f.target == name) {
        if (f.kind == proto::FaultKind::kill) {
          say("Fault injected: killing " + name);
          send_exit(handle, caf::exit_reason::kill);
        } else {
          send(caf::actor_cast<proto::FaultTarget>(handle), f);
        }
        return;
      }
      if (f.target.rfind(name + "/", 0) == 0 && name.find('/') == std::string::npos &&
          f.target != owner_target(name)) {
        send(caf::actor_cast<proto::FaultTarget>(handle), f);
        return;
      }
    }
    for (std::size_t i = 0; i < children_.size(); ++i)
      if (spec_.children[i].supervisor && children_[i].handle)
        send(caf::actor_cast<proto::FaultTarget>(children_[i].handle), f);
  }

  // "CStation1/owner" names the owner of CStation1, not a part of the station.
  static std::string owner_target(const std::string& agent) { return agent + "/owner"; }

  SupervisorSpec spec_;
  void release_handles() override {
    children_.clear();
  }

  std::vector<Child> children_;
  bool deferred_started_ = false;
  std::deque<double> restarts_;
  std::set<caf::actor_addr> stopped_;
  std::set<caf::actor_addr> departed_;
};

} // namespace

PermanentFault::PermanentFault(const std::string& why) : std::runtime_error(std::string{permanent_prefix} + why) {}

std::string permanent_fault(const caf::error& reason) {
  if (reason.category() != caf::atom("system") || !reason.context().match_element<std::string>(0)) return {};
  const std::string& text = reason.context().get_as<std::string>(0);
  if (text.rfind(permanent_prefix, 0) != 0) return {};
  return text.substr(permanent_prefix.size());
}

Supervisor spawn_supervisor(caf::actor_system& sys, Environment env, SupervisorSpec spec) {
  return spawn_counted<SupervisorActor>(sys, std::move(env), std::move(spec));
}

} // namespace hemuro::actors
