#include "runtime/run.hpp"

#include "history/jsonl.hpp"
#include "history/thinning.hpp"
#include "physics/world.hpp"
#include "protocols/registry.hpp"
#include "runtime/control_gateway.hpp"
#include "runtime/fleet_setup.hpp"
#include "runtime/outputs.hpp"
#include "runtime/run_actors.hpp"
#include "storage/journal.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/scheduler/test_coordinator.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

// The scenario's faults and the options', by time; the options' link faults win when set.
config::FaultSchedule faults_of(const PreparedRun& run, const RunOptions& options) {
  config::FaultSchedule faults = run.scenario.faults;
  faults.faults.insert(faults.faults.end(), options.faults.faults.begin(), options.faults.faults.end());
  if (options.faults.link.any()) faults.link = options.faults.link;
  std::stable_sort(faults.faults.begin(), faults.faults.end(),
                   [](const config::FaultSpec& a, const config::FaultSpec& b) { return a.at < b.at; });
  return faults;
}

// Every declared mission has a row, even one that was never booked.
// Where each robot stands when the run stops (robot_final), with its last known battery; before the run's
// end (run_ended stays the last event).
void append_final_states(history::History& h, const physics::World& world, double at) {
  std::map<std::string, double> battery;
  for (const auto& e : h)
    if (!e.robot.empty() && e.battery != -1.0) battery[e.robot] = e.battery;
  at = std::max(at, h.empty() ? 0.0 : h.back().time);
  std::optional<history::Event> ended;
  if (!h.empty() && h.back().kind == history::Kind::run_ended) {
    ended = std::move(h.back());
    h.pop_back();
    at = ended->time;
  }
  for (physics::RobotIndex i = 0; i < world.robot_count(); ++i) {
    const auto& state = world.robot(i);
    history::Event e;
    e.time = at;
    e.kind = history::Kind::robot_final;
    e.robot = world.robot_name(i);
    e.position = {state.pose.position.x(), state.pose.position.y(), state.pose.position.z()};
    e.ok = state.airborne;
    if (auto it = battery.find(e.robot); it != battery.end()) e.battery = it->second;
    h.push_back(std::move(e));
  }
  if (ended) h.push_back(std::move(*ended));
}

std::vector<history::MissionRow> missions_of(const PreparedRun& run, const history::History& h) {
  auto rows = history::mission_rows(h);
  for (const auto& m : run.scenario.missions)
    if (std::none_of(rows.begin(), rows.end(), [&](const auto& r) { return r.id == m.id; })) {
      history::MissionRow row;
      row.id = m.id;
      row.task = m.task;
      row.owner = m.owner;
      row.deadline = m.deadline;
      rows.push_back(row);
    }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return rows;
}

} // namespace

RunResult run_scenario(const PreparedRun& prepared, const RunOptions& options) {
  const ResumePoint* resume = options.resume.get();
  const std::optional<PreparedRun> moved = resume ? std::optional{resumed_run(prepared, *resume)} : std::nullopt;
  const PreparedRun& run = moved ? *moved : prepared;
  const std::uint64_t seed = options.seed.value_or(run.scenario.seed);
  const bool virtual_time = options.realtime <= 0;
  config::FaultSchedule faults = faults_of(run, options);
  if (resume)  // what fell before the resume has happened
    std::erase_if(faults.faults, [&](const config::FaultSpec& f) { return f.at < resume->resume_at; });
  if (run.backend == "ros" && virtual_time)
    throw std::invalid_argument(run.scenario.file + ": the ros backend drives real robots: it runs in real time "
                                "only (hemuro run --realtime)");

  RunActorsOptions spawn;
  spawn.sinks.terminal = options.terminal;
  spawn.faults = faults;
  spawn.expires_after = options.expires_after;
  spawn.live_feed = options.live_feed;
  spawn.local_robots = options.node.local_robots;
  spawn.defer_owners = options.node.defer_owners;
  spawn.standby_owners = options.node.standby_owners;
  spawn.standby_stations = options.node.standby_stations;
  auto context = std::make_shared<actors::RunContext>();
  EventLog events;
  std::shared_ptr<storage::AppendFile> history_stream;
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    events = open_event_log(options.out_dir / "events.log", resume != nullptr);
    spawn.sinks.events = events.logger;
    const auto journal = options.out_dir / "journal";
    if (!resume && std::filesystem::exists(journal)) {  // a run never replays another run's journals
      spdlog::info("{}: removing an earlier run's journals", journal.string());
      std::filesystem::remove_all(journal);
    }
    context->journals = storage::file_journals(journal, {options.journal_sync});
    if (options.manifest && !resume) write_run_manifest(options.out_dir, *options.manifest);
    history_stream = std::make_shared<storage::AppendFile>(journal / "history.jsonl", resume == nullptr);
  } else {
    context->journals = storage::memory_journals();
  }
  if (resume) {
    spawn.history.earlier = resume->history;
    for (auto& e : resume_events(run, *resume)) {
      if (history_stream) history_stream->write(history::to_json_line(e) + "\n");
      spawn.history.earlier.push_back(std::move(e));
    }
  }
  spawn.history.stream = history_stream;
  std::shared_ptr<physics::World> world = options.make_world ? options.make_world(run) : make_physics_world(run);
  context->seed = seed;
  context->time_scale = virtual_time ? 1.0 : options.realtime;
  context->link_faults = {faults.link.drop, faults.link.delay, faults.link.duplicate, faults.link.reorder};
  context->trace_samples = options.trace_samples && options.trace_level == actors::TraceLevel::everything;
  context->trace_level = options.trace_level;
  // Without a sink nobody reads the event lines: they are not made.
  context->log_level = spawn.sinks.events || spawn.sinks.terminal ? options.log_level : actors::LogLevel::off;
  context->sabotage = options.sabotage;

  caf::actor_system_config cfg;
  proto::register_protocols(cfg);
  if (virtual_time) cfg.set("scheduler.policy", caf::atom("testing"));
  else cfg.set("scheduler.max-threads", 2);
  if (options.node.configure) options.node.configure(cfg);

  RunResult result;
  RunSummary& summary = result.summary;
  const auto wall_start = wall_clock::now();
  {
    caf::actor_system sys{cfg};
    caf::scheduler::test_coordinator* sched =
      virtual_time ? &dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler()) : nullptr;
    if (options.node.before_spawn) options.node.before_spawn(sys);
    // A resumed run's clock starts where the earlier process's stopped.
    const double start_at = resume ? resume->resume_at : 0.0;
    const auto already = std::chrono::duration<double>(start_at / context->time_scale);
    context->origin = sys.clock().now() - std::chrono::duration_cast<caf::timespan>(already);
    const auto origin_unix = std::chrono::system_clock::now() -
                             std::chrono::duration_cast<std::chrono::system_clock::duration>(already);
    const RunActors actors = spawn_run_actors(sys, run, context, world, spawn);
    if (options.node.after_spawn)
      options.node.after_spawn(sys, actors.env, actors.root,
                               std::chrono::duration_cast<std::chrono::nanoseconds>(origin_unix.time_since_epoch()).count());

    DriveOptions drive = options.drive;
    drive.declared = run.scenario.missions.size();
    drive.max_time = run.scenario.max_time;
    drive.start_time = start_at;
    if (options.on_progress) drive.on_progress = options.on_progress;
    const std::vector<std::string> owners = owner_names(run.scenario);
    if (options.control) {
      options.control->set_can_pause(virtual_time);
      // Requests enter once the run's actors have had their first round (the owners are in the directory).
      drive.between_steps = [&sys, &actors, &owners, control = options.control, outer = drive.between_steps,
                             first_round = true]() mutable {
        if (outer) outer();
        if (!std::exchange(first_round, false)) carry_requests(sys, actors.env, owners, *control);
      };
      drive.paused = [control = options.control, outer = drive.paused] {
        return control->paused() || (outer && outer());
      };
    }
    const DriveEnd end = virtual_time ? drive_virtual(*sched, *actors.progress, context->origin, drive)
                                      : drive_realtime(*actors.progress, options.realtime, drive);

    if (options.control) options.control->close();
    auto closing = close_run(sys, actors.env, owners, end.reason);
    if (virtual_time) {
      sched->run();
      for (int i = 0; i < 100 && closing.wait_for(std::chrono::seconds(0)) != std::future_status::ready; ++i) {
        if (!sched->has_pending_timeout()) break;
        sched->trigger_timeout();
        sched->run();
      }
    }
    if (closing.wait_for(virtual_time ? std::chrono::seconds(0) : std::chrono::seconds(30)) == std::future_status::ready)
      result.history = closing.get();
    else
      spdlog::warn("the run's history could not be collected at its end");
    if (options.node.ending) options.node.ending(sys, end.reason);
    actors.stop();
    if (virtual_time) sched->run();
    else sys.await_all_actors_done();
    if (options.live_feed) options.live_feed->close();

    std::stable_sort(result.history.begin(), result.history.end(),
                     [](const history::Event& a, const history::Event& b) { return a.time < b.time; });
    append_final_states(result.history, *world, end.sim_end);
    summary = summarise(run, seed, options.realtime, result.history, *context->counters, *world,
                        *actors.directory_front_counters, *actors.logger_front_counters);
    summary.end_reason = end.reason;
    summary.sim_end_s = end.sim_end;
  }
  summary.wall_s = std::chrono::duration<double>(wall_clock::now() - wall_start).count();
  summary.realtime_factor = summary.wall_s > 0 ? summary.sim_end_s / summary.wall_s : 0.0;
  summary.verdict = history::check(result.history, check_bounds(run.scenario, faults.link.delay, options.realtime));
  if (options.terminal) options.terminal->flush();

  result.missions = missions_of(run, result.history);
  result.faults = faults;
  if (!options.out_dir.empty()) {
    if (history_stream && !history_stream->close())
      spdlog::warn("{}: {}: a resume of this run would lack some of its history", history_stream->file().string(),
                   history_stream->error());
    events.commit();
    write_missions_csv(options.out_dir / "missions.csv", result.missions);
    write_summary_json(options.out_dir / "summary.json", result.summary);
    write_history_jsonl(options.out_dir / "history.jsonl", history::thin(result.history));  // history/thinning.hpp
    // A run that ended for good has nothing to resume: the stream of every event goes, history.jsonl stays.
    std::error_code ec;
    if (history_stream && summary.end_reason != "interrupted") std::filesystem::remove(history_stream->file(), ec);
  }
  return result;
}

} // namespace hemuro::runtime
