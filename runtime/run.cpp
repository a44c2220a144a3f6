#include "runtime/run.hpp"

#include "actors/fault_injector.hpp"
#include "actors/recorder.hpp"
#include "actors/scenario_tree.hpp"
#include "actors/service_front.hpp"
#include "actors/world_actor.hpp"
#include "history/jsonl.hpp"
#include "physics/world.hpp"
#include "protocols/registry.hpp"
#include "runtime/fleet_setup.hpp"
#include "runtime/outputs.hpp"
#include "storage/journal.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/scheduler/test_coordinator.hpp>
#include <caf/send.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <set>
#include <thread>

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

struct Handles {
  caf::actor recorder;
  caf::actor directory_front;
  caf::actor logger_front;
  caf::actor world;
  caf::actor root;
  caf::actor injector;
};

actors::PlannedFault planned(const config::FaultSpec& f) {
  using K = config::FaultSpec::Kind;
  using P = actors::PlannedFault::Kind;
  const P kind = f.kind == K::crash ? P::crash : f.kind == K::kill ? P::kill : f.kind == K::mute ? P::mute
                 : f.kind == K::stall ? P::stall : P::drain;
  return {kind, f.target, f.at, f.duration, f.amount, config::describe(f)};
}

struct Closing {
  history::History history;
};

// At the stop: every owner reports what it still holds open (traced as mission_open), the end is
// traced, and the history collected.
std::future<Closing> close_run(caf::actor_system& sys, const actors::Environment& env,
                               std::vector<std::string> owners, std::string end_reason) {
  auto promise = std::make_shared<std::promise<Closing>>();
  auto answer = promise->get_future();
  sys.spawn([env, owners, end_reason, promise](caf::event_based_actor* self) {
    auto closing = std::make_shared<Closing>();
    auto pending = std::make_shared<std::size_t>(owners.size());
    auto finish = [self, env, end_reason, promise, closing] {
      history::Event e;
      e.kind = history::Kind::run_ended;
      e.reason = end_reason;
      e.time = std::chrono::duration<double>(self->clock().now() - env.run->origin).count() * env.run->time_scale;
      self->send(env.services.recorder, proto::Trace{e});
      self->request(env.services.recorder, std::chrono::seconds(30), proto::GetHistory{})
        .then(
          [promise, closing](const history::History& h) {
            closing->history = h;
            promise->set_value(std::move(*closing));
          },
          [promise, closing](const caf::error&) { promise->set_value(std::move(*closing)); });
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

double clock_seconds(caf::actor_clock::duration_type d) { return std::chrono::duration<double>(d).count(); }

bool all_done(const actors::RunProgress& p, std::size_t declared) {
  const auto booked = p.booked.load(std::memory_order_acquire);
  return booked >= declared && booked > 0 && p.ended.load(std::memory_order_acquire) >= booked;
}

Progress progress_of(const actors::RunProgress& p, double max_time, double sim_time) {
  return {sim_time, max_time, p.ended.load(), std::max<std::size_t>(p.booked.load(), 0)};
}

// Virtual time: one thread, the clock jumps from timer to timer.
std::string drive_virtual(caf::scheduler::test_coordinator& sched, const actors::RunProgress& progress,
                          std::size_t declared, double max_time, const caf::actor_clock::time_point origin,
                          double& sim_end, const std::function<void(const Progress&)>& on_progress) {
  auto last_report = wall_clock::now();
  for (;;) {
    sched.run();
    sim_end = clock_seconds(sched.clock().now() - origin);
    if (all_done(progress, declared)) return "all_missions_done";
    if (progress.gave_up.load()) return "supervision_gave_up";
    if (!sched.has_pending_timeout()) return "stalled";
    const double next = clock_seconds(sched.clock().schedule().begin()->first - origin);
    if (next > max_time) return "max_time";  // sim_end: how far the run really got
    if (on_progress && wall_clock::now() - last_report > std::chrono::milliseconds(100)) {
      last_report = wall_clock::now();
      on_progress(progress_of(progress, max_time, sim_end));
    }
    sched.trigger_timeout();
  }
}

// Real time: the actors run on CAF's threads; the driver watches the progress.
std::string drive_realtime(const actors::RunProgress& progress, std::size_t declared, double max_time, double factor,
                           double& sim_end, const std::function<void(const Progress&)>& on_progress) {
  const auto start = wall_clock::now();
  const auto wall_limit = std::chrono::duration<double>(max_time / factor);
  for (;;) {
    const double t = std::chrono::duration<double>(wall_clock::now() - start).count() * factor;
    sim_end = t;
    if (all_done(progress, declared)) return "all_missions_done";
    if (progress.gave_up.load()) return "supervision_gave_up";
    if (wall_clock::now() - start >= wall_limit) {
      sim_end = max_time;
      return "max_time";
    }
    if (on_progress) on_progress(progress_of(progress, max_time, t));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

RunSummary summarise(const PreparedRun& run, std::uint64_t seed, double realtime, const history::History& h,
                     const actors::MessageCounters& counters, const physics::World& world,
                     const actors::FrontCounters& directory_front, const actors::FrontCounters& logger_front) {
  RunSummary s;
  s.scenario = run.scenario.name;
  s.seed = seed;
  s.allocator = run.scenario.auction.allocator;
  s.backend = run.backend;
  s.realtime_requested = realtime;
  s.missions_declared = run.scenario.missions.size();
  const history::RunCounts c = history::count(h);
  s.missions_offered = c.offered;
  s.missions_completed = c.completed;
  s.missions_failed = c.failed;
  s.missions_cancelled = c.cancelled;
  s.missions_unfinished = c.open;
  s.missions_lost = c.lost + (s.missions_declared > c.booked ? s.missions_declared - c.booked : 0);
  for (const auto& [reason, n] : c.reallocations_by_reason) {
    s.reallocations += n;
    s.reallocations_by_reason[reason] = n;
  }
  s.charging_requests = c.charging_requests;
  s.charging_granted = c.charging_granted;
  s.charging_completed = c.charging_completed;
  s.charging_aborted = c.charging_aborted;
  s.charging_no_offer = c.charging_no_offer;
  s.restarts = c.restarts;
  s.makespan_s = c.makespan;
  for (std::size_t i = 0; i < world.robot_count(); ++i) {
    auto& r = s.robots[world.robot_name(i)];
    r.distance_m = world.robot(i).odometer;
    r.airborne_s = world.robot(i).airborne_time;
    r.status_end = "available";
  }
  for (const auto& e : h) {
    // A robot's last status is its agent's own last word: the directory's may be a status period old.
    if (e.kind == history::Kind::robot_status) s.robots[e.robot].status_end = e.name;
    if (e.kind == history::Kind::actor_down && s.robots.count(e.name)) s.robots[e.name].status_end = "down";
    if (e.kind == history::Kind::actor_restarted && s.robots.count(e.name)) s.robots[e.name].status_end = "available";
    if (e.kind == history::Kind::fault_injected) ++s.faults_injected[e.reason];
    if (e.kind == history::Kind::mission_completed) ++s.robots[e.robot].missions_completed;
    if (e.kind == history::Kind::robot_sample && e.battery >= 0) s.robots[e.robot].battery_end = e.battery;
  }
  s.messages = counters.total();
  for (std::size_t k = 0; k < actors::actor_kind_count; ++k) {
    const auto n = counters.received[k].load();
    if (n && static_cast<actors::ActorKind>(k) != actors::ActorKind::recorder)
      s.messages_by_receiver[std::string{actors::to_string(static_cast<actors::ActorKind>(k))}] = n;
  }
  s.link_faults = {{"dropped", counters.dropped.load()},
                   {"delayed", counters.delayed.load()},
                   {"duplicated", counters.duplicated.load()},
                   {"reordered", counters.reordered.load()}};
  s.service_messages_lost = directory_front.dropped + directory_front.refused + logger_front.dropped;
  const auto contacts = world.contacts();
  s.collisions_robot_world = contacts.robot_world;
  s.collisions_robot_robot = contacts.robot_robot;
  return s;
}

std::vector<std::string> owner_names(const config::Scenario& s) {
  std::set<std::string> names;
  for (const auto& m : s.missions) names.insert(m.owner);
  return {names.begin(), names.end()};
}

} // namespace

history::Bounds check_bounds(const config::Scenario& s, double link_delay, double realtime) {
  history::Bounds b;
  b.bid_window = s.auction.bid_window;
  b.award_window = s.auction.award_window;
  b.watchdog_grace = s.auction.watchdog_grace;
  b.charge_bid_window = s.battery.charge_bid_window;
  b.charge_award_window = s.battery.charge_award_window;
  b.slack = 5.0 + s.supervision.restart_delay + 4.0 * link_delay;
  // Against the wall clock, a busy machine delays messages by whatever its scheduler does: half a second
  // of wall time is allowed for it, in simulated seconds.
  if (realtime > 0) b.slack += 0.5 * realtime;
  return b;
}

RunResult run_scenario(const PreparedRun& run, const RunOptions& options) {
  const std::uint64_t seed = options.seed.value_or(run.scenario.seed);
  const bool virtual_time = options.realtime <= 0;
  config::FaultSchedule faults = run.scenario.faults;
  faults.faults.insert(faults.faults.end(), options.faults.faults.begin(), options.faults.faults.end());
  if (options.faults.link.any()) faults.link = options.faults.link;
  std::stable_sort(faults.faults.begin(), faults.faults.end(),
                   [](const config::FaultSpec& a, const config::FaultSpec& b) { return a.at < b.at; });

  actors::LoggerSinks sinks;
  sinks.terminal = options.terminal;
  auto context = std::make_shared<actors::RunContext>();
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    sinks.events = open_event_log(options.out_dir / "events.log");
    std::filesystem::remove_all(options.out_dir / "journal");  // a run never replays another run's journals
    context->journals = storage::file_journals(options.out_dir / "journal", {options.journal_sync});
  } else {
    context->journals = storage::memory_journals();
  }
  std::shared_ptr<physics::World> world = make_physics_world(run);
  context->seed = seed;
  context->time_scale = virtual_time ? 1.0 : options.realtime;
  context->link_faults = {faults.link.drop, faults.link.delay, faults.link.duplicate, faults.link.reorder};
  context->trace_samples = options.trace_samples;
  context->sabotage = options.sabotage;
  auto progress = std::make_shared<actors::RunProgress>();
  auto directory_counters = std::make_shared<actors::FrontCounters>();
  auto logger_counters = std::make_shared<actors::FrontCounters>();

  caf::actor_system_config cfg;
  proto::register_protocols(cfg);
  if (virtual_time) cfg.set("scheduler.policy", caf::atom("testing"));
  else cfg.set("scheduler.max-threads", 2);

  RunResult result;
  RunSummary& summary = result.summary;
  const auto wall_start = wall_clock::now();
  {
    caf::actor_system sys{cfg};
    caf::scheduler::test_coordinator* sched =
      virtual_time ? &dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler()) : nullptr;
    context->origin = sys.clock().now();
    actors::Environment env{context, {}};
    Handles h;
    env.services.recorder = actors::spawn_recorder(sys, env, progress);
    h.recorder = caf::actor_cast<caf::actor>(env.services.recorder);
    h.directory_front = actors::spawn_service_front(sys, directory_counters);
    h.logger_front = actors::spawn_service_front(sys, logger_counters);
    env.services.directory = caf::actor_cast<proto::Directory>(h.directory_front);
    env.services.logger = caf::actor_cast<proto::Logger>(h.logger_front);
    env.services.world =
      actors::spawn_world_actor(sys, env, {world, run.scenario.control_rate, run.scenario.status_period,
                                           robot_batteries(run)});
    h.world = caf::actor_cast<caf::actor>(env.services.world);
    history::Event started;
    started.kind = history::Kind::run_started;
    started.name = run.scenario.name;
    started.value = static_cast<double>(seed);
    caf::anon_send(env.services.recorder, proto::Trace{started});
    actors::ScenarioTree tree = make_scenario_tree(run, options.expires_after);
    tree.directory_front = h.directory_front;
    tree.logger_front = h.logger_front;
    tree.sinks = sinks;
    auto root = actors::spawn_scenario_supervisor(sys, env, std::move(tree));
    h.root = caf::actor_cast<caf::actor>(root);
    std::vector<actors::PlannedFault> plan;
    for (const auto& f : faults.faults) plan.push_back(planned(f));
    if (!plan.empty()) h.injector = actors::spawn_fault_injector(sys, env, root, std::move(plan));

    double sim_end = 0.0;
    const std::size_t declared = run.scenario.missions.size();
    const std::string end_reason =
      virtual_time
        ? drive_virtual(*sched, *progress, declared, run.scenario.max_time, context->origin, sim_end, options.on_progress)
        : drive_realtime(*progress, declared, run.scenario.max_time, options.realtime, sim_end, options.on_progress);

    auto closing = close_run(sys, env, owner_names(run.scenario), end_reason);
    if (virtual_time) {
      sched->run();
      for (int i = 0; i < 100 && closing.wait_for(std::chrono::seconds(0)) != std::future_status::ready; ++i) {
        if (!sched->has_pending_timeout()) break;
        sched->trigger_timeout();
        sched->run();
      }
    }
    Closing closed;
    if (closing.wait_for(virtual_time ? std::chrono::seconds(0) : std::chrono::seconds(30)) == std::future_status::ready)
      closed = closing.get();
    else
      spdlog::warn("the run's history could not be collected at its end");
    for (const auto& handle : {h.injector, h.root, h.world, h.directory_front, h.logger_front, h.recorder})
      if (handle) caf::anon_send_exit(handle, caf::exit_reason::user_shutdown);
    if (virtual_time) sched->run();
    else sys.await_all_actors_done();

    std::stable_sort(closed.history.begin(), closed.history.end(),
                     [](const history::Event& a, const history::Event& b) { return a.time < b.time; });
    result.history = std::move(closed.history);
    summary = summarise(run, seed, options.realtime, result.history, *context->counters, *world, *directory_counters,
                        *logger_counters);
    summary.end_reason = end_reason;
    summary.sim_end_s = sim_end;
  }
  summary.wall_s = std::chrono::duration<double>(wall_clock::now() - wall_start).count();
  summary.realtime_factor = summary.wall_s > 0 ? summary.sim_end_s / summary.wall_s : 0.0;
  summary.verdict = history::check(result.history, check_bounds(run.scenario, faults.link.delay, options.realtime));
  if (sinks.events) sinks.events->flush();
  if (options.terminal) options.terminal->flush();

  result.missions = history::mission_rows(result.history);
  for (const auto& m : run.scenario.missions)
    if (std::none_of(result.missions.begin(), result.missions.end(), [&](const auto& r) { return r.id == m.id; })) {
      history::MissionRow row;
      row.id = m.id;
      row.task = m.task;
      row.owner = m.owner;
      row.deadline = m.deadline;
      result.missions.push_back(row);
    }
  std::sort(result.missions.begin(), result.missions.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  result.faults = faults;
  if (!options.out_dir.empty()) {
    write_missions_csv(options.out_dir / "missions.csv", result.missions);
    write_summary_json(options.out_dir / "summary.json", result.summary);
    history::write_jsonl(options.out_dir / "history.jsonl", result.history);
  }
  return result;
}

} // namespace hemuro::runtime
