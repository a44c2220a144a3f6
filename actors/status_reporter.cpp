#include "actors/robot_modules.hpp"

#include <caf/atom.hpp>

namespace hemuro::actors {

namespace {

using report_atom = caf::atom_constant<caf::atom("report")>;
using ReporterIface = proto::StatusReporterModule::extend<caf::reacts_to<report_atom>>;

class StatusReporter : public ActorBase<ReporterIface> {
public:
  StatusReporter(caf::actor_config& cfg, Environment env, ReporterConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::reporter, config.initial.name), config_(std::move(config)),
      snapshot_(config_.initial) {}

  behavior_type make_behavior() override {
    send(this, report_atom::value);
    return {
      [this](const proto::RobotSnapshot& s) {
        // Taking work or giving it up is reported at once: owners choose whom to call from these.
        const bool changed = s.status != snapshot_.status || s.accepting != snapshot_.accepting ||
                             s.mission != snapshot_.mission;
        snapshot_ = s;
        if (changed) report();
      },
      [](const proto::InjectFault& f) { crash(f); },
      [this](report_atom) {
        report();
        delayed_send(this, after(config_.period), report_atom::value);
      },
    };
  }

private:
  void report() {
    send(services().directory, proto::AgentStatus{snapshot_.name, snapshot_.status, snapshot_.position, snapshot_.yaw,
                                                  snapshot_.battery, snapshot_.mission, now(), config_.entry,
                                                  snapshot_.accepting, snapshot_.free_at});
  }

  void release_handles() override {
    config_ = {};
    snapshot_ = {};
  }

  ReporterConfig config_;
  proto::RobotSnapshot snapshot_;
};

} // namespace

proto::StatusReporterModule spawn_status_reporter(caf::actor_system& sys, Environment env, ReporterConfig config) {
  return spawn_counted<StatusReporter>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
