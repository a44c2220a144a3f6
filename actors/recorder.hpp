#pragma once
// Recorder: the run's history (protocols/trace.hpp), kept with the run's driver.
//   receives: Trace from every actor (one traced again is kept only if it is a submission or an end
//             of a mission that the history does not yet hold as booked or ended); GetHistory
//   replies:  the history so far, in the order it arrived
//   owns:     the history, bounded per mission by the thinning rule (history/thinning.hpp); publishes the run's progress (missions booked and ended) to the driver,
//             the one place where the actors' world meets the thread that drives the run; and, when
//             given a live feed, every event with its index to whoever watches the run (the dashboard),
//             without ever waiting for them (history/live_feed.hpp: bounded, drops counted); and, when
//             given a stream, every event written through to it as it comes, before any thinning (a killed
//             process's history survives it: `hemuro run --resume`)
//   supervised by: the runtime; outside the fault model (instrumentation, like a test harness's log)

#include "actors/actor_base.hpp"
#include "history/live_feed.hpp"
#include "storage/output_file.hpp"

#include <atomic>
#include <memory>

namespace hemuro::actors {

// Read by the driving thread while the run goes on.
struct RunProgress {
  std::atomic<std::size_t> booked{0};  // missions submitted to an owner
  std::atomic<std::size_t> ended{0};   // missions completed, failed or cancelled (each counted once)
  std::atomic<double> sim_time{0.0};   // [s] of the latest event
  std::atomic<bool> gave_up{false};    // the scenario supervisor gave up: the run cannot go on
};

// Where a run's history begins and where it is written as it grows.
struct RecorderStart {
  history::History earlier;                      // a resumed run's history so far (runtime/resume.hpp)
  std::shared_ptr<storage::AppendFile> stream;   // every event as a JSON line, written through at once
                                                 // (journal/history.jsonl: what a resume reads back)
};

proto::Recorder spawn_recorder(caf::actor_system& sys, Environment env, std::shared_ptr<RunProgress> progress,
                               std::shared_ptr<history::LiveFeed> feed = nullptr, RecorderStart start = {});

} // namespace hemuro::actors
