#pragma once
// A deterministic actor system on CAF's virtual clock for actor tests: the
// services (logger, directory, world) and helpers to advance simulated time.

#include "actors/directory.hpp"
#include "actors/logger.hpp"
#include "actors/recorder.hpp"
#include "actors/world_actor.hpp"
#include "history/missions.hpp"
#include "physics/world.hpp"
#include "storage/journal.hpp"
#include "protocols/registry.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/scheduler/test_coordinator.hpp>
#include <caf/send.hpp>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>

#include <functional>
#include <memory>
#include <vector>

namespace hemuro::test_support {

inline caf::actor_system_config& virtual_config(caf::actor_system_config& cfg) {
  proto::register_protocols(cfg);
  cfg.set("scheduler.policy", caf::atom("testing"));
  return cfg;
}

class VirtualRun {
  std::ostringstream log_;  // first: the logger writes into it until the system is gone

public:
  explicit VirtualRun(std::uint64_t seed = 1, std::shared_ptr<physics::World> world = nullptr,
                      std::vector<actors::RobotBattery> batteries = {},
                      std::function<void(actors::RunContext&)> configure = {})
    : sys_(virtual_config(cfg_)), sched_(dynamic_cast<caf::scheduler::test_coordinator&>(sys_.scheduler())) {
    auto run = std::make_shared<actors::RunContext>();
    run->seed = seed;
    run->origin = sys_.clock().now();
    run->journals = storage::memory_journals();
    if (configure) configure(*run);
    context_ = run;
    env.run = context_;
    progress = std::make_shared<actors::RunProgress>();
    env.services.recorder = keep(actors::spawn_recorder(sys_, env, progress));
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_st>(log_);
    auto events = std::make_shared<spdlog::logger>("test-events", sink);
    events->set_pattern("%v");
    env.services.logger = keep(actors::spawn_logger(sys_, env, {events, nullptr}));
    env.services.directory = keep(actors::spawn_directory(sys_, env));
    world_ = world ? world : physics::make_kinematic_world(physics::make_empty_world({}));
    env.services.world = keep(actors::spawn_world_actor(sys_, env, {world_, 20.0, 1.0, std::move(batteries)}));
  }

  ~VirtualRun() {
    for (auto& h : handles_) caf::anon_send_exit(h, caf::exit_reason::user_shutdown);
    sched_.run();
  }

  caf::actor_system& sys() { return sys_; }
  physics::World& world() { return *world_; }
  const actors::MessageCounters& counters() const { return *context_->counters; }

  caf::actor_clock::time_point origin() const { return context_->origin; }

  double now() const { return std::chrono::duration<double>(sched_.clock().now() - context_->origin).count(); }

  // Runs every event due at or before simulated time t, then leaves the clock at t.
  void run_until(double t) {
    for (;;) {
      sched_.run();
      if (sched_.has_pending_timeout()) {
        const double next = std::chrono::duration<double>(sched_.clock().schedule().begin()->first - context_->origin).count();
        if (next <= t + 1e-9) {
          sched_.trigger_timeout();
          continue;
        }
      }
      const auto step = std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(t - now()));
      if (step.count() <= 0) return;
      sched_.advance_time(step);
    }
  }

  template <class Handle>
  Handle keep(Handle h) {
    handles_.push_back(caf::actor_cast<caf::actor>(h));
    return h;
  }

  // The event log so far, `[12.3456 s][Agent] text` per line.
  std::string log() const { return log_.str(); }

  // The history so far, as the recorder holds it.
  history::History history() {
    auto out = std::make_shared<history::History>();
    auto asker = sys_.spawn([r = env.services.recorder, out](caf::event_based_actor* me) {
      me->request(r, caf::infinite, proto::GetHistory{}).then([out](const history::History& h) { *out = h; });
    });
    sched_.run();
    caf::anon_send_exit(asker, caf::exit_reason::user_shutdown);
    sched_.run();
    return *out;
  }

  std::size_t count(history::Kind kind) {
    std::size_t n = 0;
    for (const auto& e : history()) n += e.kind == kind;
    return n;
  }

  // The missions.csv row of a mission, from the history.
  history::MissionRow row(const std::string& id) {
    for (auto& r : history::mission_rows(history()))
      if (r.id == id) return r;
    return {};
  }

  actors::Environment env;
  std::shared_ptr<actors::RunProgress> progress;

private:
  caf::actor_system_config cfg_;
  caf::actor_system sys_;
  caf::scheduler::test_coordinator& sched_;
  std::shared_ptr<const actors::RunContext> context_;
  std::shared_ptr<physics::World> world_;
  std::vector<caf::actor> handles_;
};

} // namespace hemuro::test_support
