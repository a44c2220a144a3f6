#include "runtime/run_actors.hpp"

#include "actors/fault_injector.hpp"
#include "actors/scenario_tree.hpp"
#include "actors/world_actor.hpp"
#include "runtime/fleet_setup.hpp"

#include <caf/event_based_actor.hpp>
#include <caf/send.hpp>

#include <set>

namespace hemuro::runtime {

namespace {

actors::PlannedFault planned(const config::FaultSpec& f) {
  using K = config::FaultSpec::Kind;
  using P = actors::PlannedFault::Kind;
  const P kind = f.kind == K::crash ? P::crash : f.kind == K::kill ? P::kill : f.kind == K::mute ? P::mute
                 : f.kind == K::stall ? P::stall : P::drain;
  return {kind, f.target, f.at, f.duration, f.amount, config::describe(f)};
}

} // namespace

void RunActors::stop() const {
  for (const auto& handle : {injector, root, world, directory_front, logger_front, recorder})
    if (handle) caf::anon_send_exit(handle, caf::exit_reason::user_shutdown);
}

RunActors spawn_run_actors(caf::actor_system& sys, const PreparedRun& run, std::shared_ptr<actors::RunContext> context,
                           std::shared_ptr<physics::World> world, const RunActorsOptions& options) {
  RunActors a;
  a.env = actors::Environment{context, {}};
  a.progress = std::make_shared<actors::RunProgress>();
  a.directory_front_counters = std::make_shared<actors::FrontCounters>();
  a.logger_front_counters = std::make_shared<actors::FrontCounters>();
  const bool resumed = !options.history.earlier.empty();
  a.env.services.recorder = actors::spawn_recorder(sys, a.env, a.progress, options.live_feed, options.history);
  a.recorder = caf::actor_cast<caf::actor>(a.env.services.recorder);
  a.directory_front = actors::spawn_service_front(sys, a.directory_front_counters);
  a.logger_front = actors::spawn_service_front(sys, a.logger_front_counters);
  a.env.services.directory = caf::actor_cast<proto::Directory>(a.directory_front);
  a.env.services.logger = caf::actor_cast<proto::Logger>(a.logger_front);
  a.env.services.world = actors::spawn_world_actor(
    sys, a.env, {std::move(world), run.scenario.control_rate, run.scenario.status_period, robot_batteries(run)});
  a.world = caf::actor_cast<caf::actor>(a.env.services.world);
  history::Event started;
  started.kind = history::Kind::run_started;
  started.name = run.scenario.name;
  started.value = static_cast<double>(context->seed);
  if (!resumed) caf::anon_send(a.env.services.recorder, proto::Trace{started});
  actors::ScenarioTree tree = make_scenario_tree(run, options.expires_after);
  if (options.local_robots)
    std::erase_if(tree.robots, [&](const actors::RobotAgentConfig& r) { return !options.local_robots->count(r.robot.name); });
  tree.directory_front = a.directory_front;
  tree.logger_front = a.logger_front;
  tree.sinks = options.sinks;
  tree.defer_owners = options.defer_owners;
  for (auto& o : tree.owners)
    if (auto it = options.standby_owners.find(o.name); it != options.standby_owners.end()) o.standby = it->second;
  for (auto& st : tree.stations)
    if (auto it = options.standby_stations.find(st.name); it != options.standby_stations.end()) st.standby = it->second;
  auto root = actors::spawn_scenario_supervisor(sys, a.env, std::move(tree));
  a.root = caf::actor_cast<caf::actor>(root);
  std::vector<actors::PlannedFault> plan;
  for (const auto& f : options.faults.faults) plan.push_back(planned(f));
  if (!plan.empty()) a.injector = actors::spawn_fault_injector(sys, a.env, root, std::move(plan));
  return a;
}

std::vector<std::string> owner_names(const config::Scenario& s) {
  std::set<std::string> names;
  for (const auto& m : s.missions) names.insert(m.owner);
  return {names.begin(), names.end()};
}

std::future<history::History> close_run(caf::actor_system& sys, const actors::Environment& env,
                               std::vector<std::string> owners, std::string end_reason) {
  auto promise = std::make_shared<std::promise<history::History>>();
  auto answer = promise->get_future();
  sys.spawn([env, owners, end_reason, promise](caf::event_based_actor* self) {
    auto pending = std::make_shared<std::size_t>(owners.size());
    auto finish = [self, env, end_reason, promise] {
      history::Event e;
      e.kind = history::Kind::run_ended;
      e.reason = end_reason;
      e.time = std::chrono::duration<double>(self->clock().now() - env.run->origin).count() * env.run->time_scale;
      self->send(env.services.recorder, proto::Trace{e});
      self->request(env.services.recorder, std::chrono::seconds(30), proto::GetHistory{})
        .then(
          [promise](const history::History& h) { promise->set_value(h); },
          [promise](const caf::error&) { promise->set_value({}); });
    };
    if (owners.empty()) return finish();
    auto one_done = [pending, finish] {
      if (--*pending == 0) finish();
    };
    for (const auto& name : owners) {
      self->request(env.services.directory, std::chrono::seconds(1), proto::FindOwner{name})
        .then(
          [self, env, name, one_done](const std::vector<proto::OwnerEntry>& found) {
            if (found.empty()) return one_done();
            self->request(found.front().owner, std::chrono::seconds(1), proto::ListMissions{})
              .then(
                [self, env, name, one_done](const std::vector<proto::MissionEntry>& missions) {
                  for (const auto& m : missions) {
                    if (m.phase == "completed" || m.phase == "failed" || m.phase == "cancelled") continue;
                    history::Event e;
                    e.kind = history::Kind::mission_open;
                    e.mission = m.spec.offer.mission;
                    e.owner = name;
                    e.robot = m.executor;
                    e.reason = "open when the run stopped (" + m.phase + ")";
                    e.time = std::chrono::duration<double>(self->clock().now() - env.run->origin).count() *
                             env.run->time_scale;
                    self->send(env.services.recorder, proto::Trace{e});
                  }
                  one_done();
                },
                [one_done](const caf::error&) { one_done(); });
          },
          [one_done](const caf::error&) { one_done(); });
    }
  });
  return answer;
}

} // namespace hemuro::runtime
