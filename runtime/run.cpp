#include "runtime/run.hpp"

#include "actors/directory.hpp"
#include "actors/fleet_supervisor.hpp"
#include "actors/logger.hpp"
#include "actors/world_actor.hpp"
#include "physics/world.hpp"
#include "protocols/registry.hpp"
#include "runtime/fleet_setup.hpp"
#include "runtime/outputs.hpp"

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

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

struct Services {
  proto::Logger logger;
  proto::Directory directory;
  proto::WorldService world;
  actors::FleetSupervisor supervisor;
};

// Owners that went down, reported by the supervisor (its thread in real time).
struct LostOwners {
  std::mutex mutex;
  std::set<std::string> names;
};

Services spawn_all(caf::actor_system& sys, const PreparedRun& run, std::shared_ptr<const actors::RunContext> context,
                   std::shared_ptr<physics::World> world, actors::LoggerSinks sinks,
                   std::shared_ptr<actors::RunRecord> record, std::shared_ptr<LostOwners> lost) {
  Services s;
  actors::Environment env{context, {}};
  s.logger = actors::spawn_logger(sys, env, std::move(sinks), std::move(record));
  env.services.logger = s.logger;
  s.directory = actors::spawn_directory(sys, env);
  env.services.directory = s.directory;
  s.world = actors::spawn_world_actor(sys, env, {std::move(world), run.scenario.control_rate, run.scenario.status_period});
  env.services.world = s.world;
  s.supervisor = actors::spawn_fleet_supervisor(sys, env, make_fleet_config(run), [lost](const std::string& owner) {
    std::lock_guard lock{lost->mutex};
    lost->names.insert(owner);
  });
  return s;
}

using Statuses = std::vector<proto::AgentStatus>;

// The directory's last word on every robot, asked just before the actors stop.
std::future<Statuses> ask_final_statuses(caf::actor_system& sys, const proto::Directory& directory) {
  auto promise = std::make_shared<std::promise<Statuses>>();
  auto answer = promise->get_future();
  sys.spawn([directory, promise](caf::event_based_actor* self) {
    self->request(directory, std::chrono::seconds(5), proto::DirectorySnapshot{})
      .then([promise](const Statuses& s) { promise->set_value(s); },
            [promise](const caf::error&) { promise->set_value({}); });
  });
  return answer;
}

void stop_all(const Services& s) {
  caf::anon_send_exit(s.supervisor, caf::exit_reason::user_shutdown);
  caf::anon_send_exit(s.world, caf::exit_reason::user_shutdown);
  caf::anon_send_exit(s.directory, caf::exit_reason::user_shutdown);
  caf::anon_send_exit(s.logger, caf::exit_reason::user_shutdown);
}

Progress progress_of(const actors::RunRecord& record, double max_time, double sim_time) {
  std::lock_guard lock{record.mutex};
  return {sim_time, max_time, record.completed + record.failed, record.expected};
}

double clock_seconds(caf::actor_clock::duration_type d) { return std::chrono::duration<double>(d).count(); }

// Virtual time: one thread, the clock jumps from timer to timer.
std::string drive_virtual(caf::actor_system& sys, const actors::RunRecord& record, double max_time,
                          const caf::actor_clock::time_point origin, double& sim_end,
                          const std::function<void(const Progress&)>& on_progress) {
  auto& sched = dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler());
  auto last_report = wall_clock::now();
  for (;;) {
    sched.run();
    sim_end = clock_seconds(sched.clock().now() - origin);
    {
      std::lock_guard lock{record.mutex};
      if (record.all_terminal()) return "all_missions_done";
    }
    if (!sched.has_pending_timeout()) return "stalled";
    const double next = clock_seconds(sched.clock().schedule().begin()->first - origin);
    if (next > max_time) {
      sim_end = max_time;
      return "max_time";
    }
    if (on_progress && wall_clock::now() - last_report > std::chrono::milliseconds(100)) {
      last_report = wall_clock::now();
      on_progress(progress_of(record, max_time, sim_end));
    }
    sched.trigger_timeout();
  }
}

// Real time: the actors run on CAF's threads; we wait for the record to fill.
std::string drive_realtime(actors::RunRecord& record, double max_time, double factor, double& sim_end,
                           const std::function<void(const Progress&)>& on_progress) {
  const auto start = wall_clock::now();
  const auto wall_limit = std::chrono::duration<double>(max_time / factor);
  std::unique_lock lock{record.mutex};
  for (;;) {
    if (record.all_terminal()) {
      sim_end = std::chrono::duration<double>(wall_clock::now() - start).count() * factor;
      return "all_missions_done";
    }
    const auto elapsed = wall_clock::now() - start;
    if (elapsed >= wall_limit) {
      sim_end = max_time;
      return "max_time";
    }
    record.changed.wait_for(lock, std::chrono::milliseconds(100));
    if (on_progress) {
      const double t = std::chrono::duration<double>(wall_clock::now() - start).count() * factor;
      Progress p{t, max_time, record.completed + record.failed, record.expected};
      lock.unlock();
      on_progress(p);
      lock.lock();
    }
  }
}

RunSummary summarise(const PreparedRun& run, std::uint64_t seed, double realtime, const actors::RunRecord& record,
                     const actors::MessageCounters& counters, const physics::World& world,
                     const std::set<std::string>& lost_owners) {
  RunSummary s;
  s.scenario = run.scenario.name;
  s.seed = seed;
  s.allocator = run.scenario.auction.allocator;
  s.backend = run.backend;
  s.realtime_requested = realtime;
  s.missions_declared = run.scenario.missions.size();
  std::map<std::string, std::string> owner_of;
  for (const auto& m : run.scenario.missions) owner_of[m.id] = m.owner;
  for (const auto& m : run.scenario.missions) {
    auto it = record.missions.find(m.id);
    const actors::MissionRow* row = it == record.missions.end() ? nullptr : &it->second;
    if (row && row->offered >= 0) ++s.missions_offered;
    if (row && row->status == "Complete") {
      ++s.missions_completed;
      ++s.robots[row->executor].missions_completed;
    } else if (row && row->status == "Failed") {
      ++s.missions_failed;
    } else if (lost_owners.count(m.owner)) {
      ++s.missions_lost;
    } else {
      ++s.missions_unfinished;
    }
  }
  for (const auto& [reason, n] : record.reallocations_by_reason) {
    s.reallocations += n;
    s.reallocations_by_reason[reason] = n;
  }
  s.charging_requests = record.charging_requests;
  s.charging_granted = record.charging_granted;
  s.charging_completed = record.charging_completed;
  s.charging_aborted = record.charging_aborted;
  s.charging_no_offer = record.charging_no_offer;
  s.makespan_s = record.last_terminal;
  s.messages = counters.total();
  for (std::size_t k = 0; k < actors::actor_kind_count; ++k) {
    const auto n = counters.received[k].load();
    if (n) s.messages_by_receiver[std::string{actors::to_string(static_cast<actors::ActorKind>(k))}] = n;
  }
  const auto contacts = world.contacts();
  s.collisions_robot_world = contacts.robot_world;
  s.collisions_robot_robot = contacts.robot_robot;
  for (std::size_t i = 0; i < world.robot_count(); ++i) {
    auto& r = s.robots[world.robot_name(i)];
    r.distance_m = world.robot(i).odometer;
    r.airborne_s = world.robot(i).airborne_time;
  }
  return s;
}

} // namespace

RunResult run_scenario(const PreparedRun& run, const RunOptions& options) {
  const std::uint64_t seed = options.seed.value_or(run.scenario.seed);
  const bool virtual_time = options.realtime <= 0;

  actors::LoggerSinks sinks;
  sinks.terminal = options.terminal;
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    sinks.events = open_event_log(options.out_dir / "events.log");
  }
  auto record = std::make_shared<actors::RunRecord>();
  record->expected = run.scenario.missions.size();
  auto lost = std::make_shared<LostOwners>();
  std::shared_ptr<physics::World> world = make_physics_world(run);
  auto context = std::make_shared<actors::RunContext>();
  context->seed = seed;
  context->time_scale = virtual_time ? 1.0 : options.realtime;

  caf::actor_system_config cfg;
  proto::register_protocols(cfg);
  if (virtual_time) cfg.set("scheduler.policy", caf::atom("testing"));
  else cfg.set("scheduler.max-threads", 2);

  RunSummary summary;
  const auto wall_start = wall_clock::now();
  {
    caf::actor_system sys{cfg};
    context->origin = sys.clock().now();
    const Services services = spawn_all(sys, run, context, world, sinks, record, lost);
    double sim_end = 0.0;
    const std::string end_reason =
      virtual_time ? drive_virtual(sys, *record, run.scenario.max_time, context->origin, sim_end, options.on_progress)
                   : drive_realtime(*record, run.scenario.max_time, options.realtime, sim_end, options.on_progress);
    auto answer = ask_final_statuses(sys, services.directory);
    if (virtual_time) dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler()).run();
    const Statuses statuses =
      answer.wait_for(virtual_time ? std::chrono::seconds(0) : std::chrono::seconds(2)) == std::future_status::ready
        ? answer.get()
        : Statuses{};
    stop_all(services);
    if (virtual_time) dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler()).run();
    else sys.await_all_actors_done();
    std::set<std::string> lost_owners;
    {
      std::lock_guard lock{lost->mutex};
      lost_owners = lost->names;
    }
    std::lock_guard lock{record->mutex};
    summary = summarise(run, seed, options.realtime, *record, *context->counters, *world, lost_owners);
    for (const auto& st : statuses) {
      auto& r = summary.robots[st.name];
      r.battery_end = st.battery;
      r.status_end = std::string{proto::to_string(st.status)};
    }
    summary.end_reason = end_reason;
    summary.sim_end_s = sim_end;
  }
  summary.wall_s = std::chrono::duration<double>(wall_clock::now() - wall_start).count();
  summary.realtime_factor = summary.wall_s > 0 ? summary.sim_end_s / summary.wall_s : 0.0;
  if (sinks.events) sinks.events->flush();
  if (options.terminal) options.terminal->flush();

  RunResult result;
  result.summary = summary;
  {
    std::lock_guard lock{record->mutex};
    for (const auto& [id, row] : record->missions) result.missions.push_back(row);
    for (const auto& m : run.scenario.missions)
      if (!record->missions.count(m.id)) {
        actors::MissionRow row;
        row.id = m.id;
        row.task = m.task;
        row.owner = m.owner;
        row.deadline = m.deadline;
        row.status = "Pending";
        result.missions.push_back(row);
      }
  }
  std::sort(result.missions.begin(), result.missions.end(),
            [](const actors::MissionRow& a, const actors::MissionRow& b) { return a.id < b.id; });
  if (!options.out_dir.empty()) {
    write_missions_csv(options.out_dir / "missions.csv", result.missions);
    write_summary_json(options.out_dir / "summary.json", result.summary);
  }
  return result;
}

} // namespace hemuro::runtime
