#pragma once
// A batch: many runs of one or more scenarios over a sweep of parameter
// values and seeds, in parallel threads of this process. Every run has its
// own actor system in virtual time and shares only immutable data with the
// others: the prepared worlds and robot bodies, loaded once for the whole
// batch. Each run gives exactly what `hemuro run` gives with the same
// parameters and seed, and writes the same files into its own folder.

#include "config/sweep.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

// One run of the plan.
struct BatchRun {
  std::string scenario_file;
  config::ParameterSettings settings;  // the sweep's values for this run
  std::optional<std::uint64_t> seed;   // none: the scenario's
};

// Every combination: groups in order, then each axis's values (the first
// axis varies slowest; a group's own axes before the common ones), then the seeds.
std::vector<BatchRun> plan_batch(const config::Sweep& sweep);

struct BatchRunResult {
  std::size_t index = 0;                        // in the plan
  BatchRun run;
  std::shared_ptr<const PreparedRun> prepared;  // its scenario with the parameters' values
  std::uint64_t seed = 0;                       // the seed it ran with
  std::filesystem::path folder;                 // its outputs, relative to the batch's folder
  RunResult result;
  std::optional<double> energy_used_pct;        // all robots, from its history.jsonl when it wrote one
};

struct BatchProgress {
  std::size_t done = 0;
  std::size_t total = 0;
  double wall_s = 0.0;                          // since the runs started
};

struct BatchOptions {
  unsigned jobs = 0;                            // threads; 0: the number of cores
  std::filesystem::path out_dir;                // runs/<folder>/ per run; empty: no files
  std::function<void(const BatchProgress&)> on_progress;  // after each run, one call at a time
  std::function<void(const BatchRunResult&)> after_run;   // on the run's thread, after its files are written
};

struct BatchResult {
  std::vector<BatchRunResult> runs;             // in plan order
  std::size_t world_loads = 0;                  // worlds read from their files for the whole batch
  std::size_t urdf_loads = 0;
  unsigned jobs = 0;
  double prepare_wall_s = 0.0;                  // loading and checking every run before the first starts
  double wall_s = 0.0;                          // running them
};

// Prepares every run (an error in any stops the batch before a run starts:
// config::ConfigError naming the file, the entry and the setting), then runs
// them on `options.jobs` threads.
BatchResult run_batch(const std::vector<BatchRun>& plan, const BatchOptions& options);

// `runs/007_hospital_robots=4_rounds=2_seed=3`: unique, sorted like the plan.
std::filesystem::path run_folder(std::size_t index, std::size_t total, const std::string& scenario,
                                 const config::ParameterSettings& settings, std::uint64_t seed);

} // namespace hemuro::runtime
