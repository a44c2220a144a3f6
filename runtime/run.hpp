#pragma once
// Runs a prepared scenario: builds the actor system, spawns the services and
// the fleet, drives simulated time and collects the outcome.
//
// Virtual time (the default): CAF's testing scheduler on one thread; the
// clock jumps from one timer to the next, so a run is as fast as the CPU
// allows and the same seed replays the same events in the same order.
// Real time (realtime > 0): CAF's threaded scheduler against the wall clock,
// `realtime` simulated seconds per wall second; the same actors, the same
// protocol, no replay guarantee (this is what distributed runs and a live
// dashboard use).

#include "actors/run_record.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run_summary.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace spdlog {
class logger;
}

namespace hemuro::runtime {

struct Progress {
  double sim_time = 0.0;        // [s]
  double max_time = 0.0;        // [s]
  std::size_t missions_done = 0;
  std::size_t missions_total = 0;
};

struct RunOptions {
  std::optional<std::uint64_t> seed;            // overrides the scenario's seed
  std::filesystem::path out_dir;                // events.log, missions.csv, summary.json; empty: no files
  double realtime = 0.0;                        // 0: virtual time; F > 0: F simulated seconds per wall second
  std::shared_ptr<spdlog::logger> terminal;     // `[Agent] text` lines; null: none
  std::function<void(const Progress&)> on_progress; // called now and then from the driving thread
};

struct RunResult {
  RunSummary summary;
  std::vector<actors::MissionRow> missions;     // by mission id
};

RunResult run_scenario(const PreparedRun& run, const RunOptions& options);

} // namespace hemuro::runtime
