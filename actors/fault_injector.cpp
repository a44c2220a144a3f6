#include "actors/fault_injector.hpp"

#include <caf/atom.hpp>

namespace hemuro::actors {

namespace {

using fire_atom = caf::atom_constant<caf::atom("fire")>;
using InjectorIface = caf::typed_actor<caf::reacts_to<fire_atom, std::size_t>>;

proto::FaultKind fault_kind(PlannedFault::Kind k) {
  switch (k) {
    case PlannedFault::Kind::kill: return proto::FaultKind::kill;
    case PlannedFault::Kind::mute: return proto::FaultKind::mute;
    default: return proto::FaultKind::crash;
  }
}

std::string_view kind_name(PlannedFault::Kind k) {
  switch (k) {
    case PlannedFault::Kind::crash: return "crash";
    case PlannedFault::Kind::kill: return "kill";
    case PlannedFault::Kind::mute: return "mute";
    case PlannedFault::Kind::stall: return "stall";
    case PlannedFault::Kind::drain: return "drain";
  }
  return "?";
}

class FaultInjector : public ActorBase<InjectorIface> {
public:
  FaultInjector(caf::actor_config& cfg, Environment env, Supervisor root, std::vector<PlannedFault> faults)
    : ActorBase(cfg, std::move(env), ActorKind::supervisor, "Faults"), root_(std::move(root)),
      faults_(std::move(faults)) {}

  behavior_type make_behavior() override {
    for (std::size_t i = 0; i < faults_.size(); ++i) delayed_send(this, after(faults_[i].at - now()), fire_atom::value, i);
    return {
      [this](fire_atom, std::size_t i) { fire(faults_.at(i)); },
    };
  }

private:
  void fire(const PlannedFault& f) {
    say("Injecting: " + f.text);
    history::Event e;
    e.kind = history::Kind::fault_injected;
    e.name = f.target;
    e.reason = std::string{kind_name(f.kind)};
    e.detail = f.text;
    e.value = f.kind == PlannedFault::Kind::drain ? f.amount : f.duration;
    trace(std::move(e));
    switch (f.kind) {
      case PlannedFault::Kind::stall: return send(services().world, proto::StallRobot{f.target, f.duration});
      case PlannedFault::Kind::drain:
        return send(services().world, proto::DrainBattery{f.target, f.amount, "sudden battery loss"});
      default:
        return send(root_, proto::InjectFault{f.target, fault_kind(f.kind), f.duration, "injected: " + f.text});
    }
  }

  void release_handles() override {
    root_ = nullptr;
  }

  Supervisor root_;
  std::vector<PlannedFault> faults_;
};

} // namespace

caf::actor spawn_fault_injector(caf::actor_system& sys, Environment env, Supervisor root,
                                std::vector<PlannedFault> faults) {
  return caf::actor_cast<caf::actor>(spawn_counted<FaultInjector>(sys, std::move(env), std::move(root), std::move(faults)));
}

} // namespace hemuro::actors
