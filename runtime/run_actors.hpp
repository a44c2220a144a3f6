#pragma once
// The actors of one run, spawned into an actor system: the recorder, the
// services' fronts, the world, the supervision tree and the fault injector,
// and what stops them; plus the run's closing, which collects its history.
// run_scenario uses them in one process; distributed nodes spawn parts of them.

#include "actors/environment.hpp"
#include "actors/logger.hpp"
#include "actors/recorder.hpp"
#include "actors/service_front.hpp"
#include "config/fault_schedule.hpp"
#include "history/event.hpp"
#include "history/live_feed.hpp"
#include "runtime/prepared_run.hpp"

#include <caf/actor.hpp>
#include <caf/actor_system.hpp>

#include <atomic>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hemuro::physics {
class World;
}

namespace hemuro::runtime {

struct RunActors {
  actors::Environment env;                             // what every actor of the run is given
  std::shared_ptr<actors::RunProgress> progress;       // the recorder's, for the driver
  std::shared_ptr<actors::FrontCounters> directory_front_counters;
  std::shared_ptr<actors::FrontCounters> logger_front_counters;
  caf::actor recorder, directory_front, logger_front, world, root, injector;

  // Ends them all (the supervision tree takes its children with it).
  void stop() const;
};

struct RunActorsOptions {
  actors::LoggerSinks sinks;
  config::FaultSchedule faults;   // the crash, kill, mute, stall and drain faults to inject
  double expires_after = 0.0;     // [s] > 0: absolute deadline for missions the scenario leaves without
  std::shared_ptr<history::LiveFeed> live_feed;  // the recorder publishes every event to it; null: none
  std::optional<std::set<std::string>> local_robots;  // the robots this process hosts; none given: all of them
  bool defer_owners = false;      // the owners start on start_deferred_atom to `root` (actors/supervisor.hpp)
  // Owners that run on other nodes: held back while their flag is set (actors/supervisor.hpp's standby).
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby_owners;
  std::map<std::string, std::shared_ptr<std::atomic<bool>>> standby_stations;
  actors::RecorderStart history;  // a resumed run's history so far (then no run_started), and the stream
};

RunActors spawn_run_actors(caf::actor_system& sys, const PreparedRun& run, std::shared_ptr<actors::RunContext> context,
                           std::shared_ptr<physics::World> world, const RunActorsOptions& options);

// The owning agents of a scenario's missions.
std::vector<std::string> owner_names(const config::Scenario& scenario);

// At the stop: every owner reports what it still holds open (traced as mission_open), the end is
// traced, and the history collected. In virtual time, run the scheduler until the future is ready.
std::future<history::History> close_run(caf::actor_system& sys, const actors::Environment& env,
                                        std::vector<std::string> owners, std::string end_reason);

} // namespace hemuro::runtime
