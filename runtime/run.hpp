#pragma once
// Runs a prepared scenario: builds the actor system, spawns the services and
// the supervision tree, injects the faults of its schedule, drives simulated
// time, and collects the outcome from the run's history.
//
// Virtual time (the default): CAF's testing scheduler on one thread; the
// clock jumps from one timer to the next, so a run is as fast as the CPU
// allows and the same seed replays the same events in the same order.
// Real time (realtime > 0): CAF's threaded scheduler against the wall clock,
// `realtime` simulated seconds per wall second; the same actors, the same
// protocol, no replay guarantee (this is what distributed runs and a live
// dashboard use).
//
// Outputs (when out_dir is set): events.log, missions.csv, summary.json (with
// the invariant checker's verdict), history.jsonl, each written whole or not at
// all (runtime/outputs.hpp); and journal/ (the durable actors' journals and the
// history as it is recorded, fresh for every run but a resumed one: see
// runtime/resume.hpp). A run stops early, as `interrupted`, when
// runtime/interrupt.hpp's flag is set, and writes its outputs as at any end.

#include "actors/environment.hpp"
#include "config/fault_schedule.hpp"
#include "history/invariants.hpp"
#include "history/missions.hpp"
#include "runtime/clock_driver.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/resume.hpp"
#include "runtime/run_control.hpp"
#include "runtime/run_manifest.hpp"
#include "runtime/run_summary.hpp"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace caf {
class actor;
class actor_system;
class actor_system_config;
}
namespace spdlog {
class logger;
}
namespace hemuro::physics {
class World;
}

namespace hemuro::runtime {

// A run's part in a distributed run (cluster/world_node.hpp): the robots this process hosts, and hooks
// at the points where nodes meet the run. Empty: a single-process run.
struct NodeHooks {
  std::optional<std::set<std::string>> local_robots;         // none given: every robot of the scenario
  std::function<void(caf::actor_system_config&)> configure;  // before the actor system exists (the middleman)
  // Before the run's actors are spawned and its clock starts: the world node waits here for its nodes
  // (and throws when they do not come).
  std::function<void(caf::actor_system&)> before_spawn;
  // The owners start only when the scenario supervisor (`root`, given to after_spawn) is sent
  // actors::start_deferred_atom: the world node does so once every node's robots are in the directory.
  bool defer_owners = false;
  // The owners hosted by other nodes: this process holds each back while its flag is set, and starts it
  // (from its journal) when the flag is cleared and the scenario supervisor is sent actors::release_atom.
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby_owners;
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby_stations;  // the same, of charging stations
  // Once they are spawned: the clock's origin on the system clock [ns since the epoch].
  std::function<void(caf::actor_system&, const actors::Environment&, const caf::actor& root, std::int64_t origin_unix_ns)>
    after_spawn;
  // At the end, after the history is collected and before the actors stop.
  std::function<void(caf::actor_system&, const std::string& end_reason)> ending;
};

struct RunOptions {
  std::optional<std::uint64_t> seed;            // overrides the scenario's seed
  std::filesystem::path out_dir;                // the outputs; empty: no files
  double realtime = 0.0;                        // 0: virtual time; F > 0: F simulated seconds per wall second
  std::shared_ptr<spdlog::logger> terminal;     // `[Agent] text` lines; null: none
  std::function<void(const Progress&)> on_progress; // called now and then from the driving thread
  DriveOptions drive;                           // pace, pause and a hook between steps (declared, max_time: the scenario's)
  config::FaultSchedule faults;                 // added to the scenario's (link faults: these win when set)
  bool journal_sync = true;                     // wait for the disk at the journals' sync points
  bool trace_samples = true;                    // robot positions and batteries in the history
  actors::TraceLevel trace_level = actors::TraceLevel::everything;  // missions: the lifecycle only (at scale)
  actors::LogLevel log_level = actors::LogLevel::info;  // debug: also every bid; off: no event lines made
  double expires_after = 0.0;                   // [s] > 0: absolute deadline for missions the scenario leaves without
  actors::Sabotage sabotage;                    // tests only: deliberate bugs
  // Watching and steering the run from other threads (the dashboard): every recorded event is published
  // to live_feed (closed at the run's end); control's requests enter the run on the driving thread, its
  // pause holds virtual time (closed at the run's end: later requests fail with RunEnded).
  std::shared_ptr<history::LiveFeed> live_feed;
  std::shared_ptr<RunControl> control;
  // Builds the run's physics world, its robots added (the ros backend's: ros/ros_run.hpp); null: the
  // scenario's kinematic or Bullet world.
  std::function<std::shared_ptr<physics::World>(const PreparedRun&)> make_world;
  NodeHooks node;                               // distributed runs only
  // Non-null: continue the run in out_dir whose process ended (runtime/resume.hpp), from where it stopped.
  std::shared_ptr<const ResumePoint> resume;
  std::optional<RunManifest> manifest;          // written to out_dir/run.json as the run starts (not on a resume)
};

struct RunResult {
  RunSummary summary;
  std::vector<history::MissionRow> missions;    // by mission id
  history::History history;
  config::FaultSchedule faults;                 // what was injected (the scenario's and the options')
};

RunResult run_scenario(const PreparedRun& run, const RunOptions& options);

// The invariant checker's bounds for a scenario's protocol timings (with the run's link delay [s]
// and real-time factor, 0 in virtual time).
history::Bounds check_bounds(const config::Scenario& scenario, double link_delay = 0.0, double realtime = 0.0);

} // namespace hemuro::runtime
