#pragma once
// A batch: many runs of one or more scenarios over a sweep of parameter
// values and seeds, in parallel threads of this process. Every run has its
// own actor system in virtual time and shares only immutable data with the
// others: the prepared worlds and robot bodies, loaded once for the whole
// batch. Each run gives exactly what `hemuro run` gives with the same
// parameters and seed, and writes the same files into its own folder, then
// its record (run_record.hpp) as run.json.
//
// A batch may be one shard of a sweep split over machines (shards.hpp): it
// then makes only that shard's runs and writes shards/<I-of-N>/shard.json
// (batch_manifest.hpp) and the shard's table.csv, for `--merge`. With resume,
// a run whose folder already holds its complete record is kept, not made again.

#include "runtime/batch_plan.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "runtime/run_record.hpp"
#include "runtime/shards.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

// A run that has just ended, for BatchOptions::after_run.
struct BatchRunResult {
  std::size_t index = 0;                        // in the plan
  BatchRun run;
  std::shared_ptr<const PreparedRun> prepared;  // its scenario with the parameters' values
  std::uint64_t seed = 0;                       // the seed it ran with
  std::filesystem::path folder;                 // its outputs, relative to the batch's folder
  RunResult result;
};

struct BatchProgress {
  std::size_t done = 0;                         // runs made so far
  std::size_t total = 0;                        // runs to make (a shard's, without those resumed)
  double wall_s = 0.0;                          // since the runs started
};

struct BatchOptions {
  unsigned jobs = 0;                            // threads; 0: the number of cores
  std::filesystem::path out_dir;                // runs/<folder>/ per run; empty: no files
  std::optional<Shard> shard;                   // only its runs, and shards/<I-of-N>/ (needs out_dir)
  bool resume = false;                          // keep complete runs of the same identity (needs out_dir)
  std::string kind = "batch";                   // for the shard's manifest: "batch" or "compare"
  std::vector<std::string> allocators;          // compare's, for the manifest
  std::function<void(const BatchProgress&)> on_progress;  // after each run, one call at a time
  std::function<void(const BatchRunResult&)> after_run;   // on the run's thread, after its files, before run.json
};

struct BatchResult {
  std::vector<RunRecord> runs;                  // this shard's runs (every run without one), in plan order
  std::size_t planned = 0;                      // runs in the whole plan
  std::size_t made = 0, resumed = 0;            // of `runs`: made now, found complete (resume)
  std::string sweep_digest;                     // batch_identity.hpp
  std::size_t world_loads = 0;                  // worlds read from their files for the whole batch
  std::size_t urdf_loads = 0;
  unsigned jobs = 0;
  double prepare_wall_s = 0.0;                  // loading and checking before the first run starts
  double wall_s = 0.0;                          // running them
};

// Loads every configuration of the plan (an error in any stops the batch
// before a run starts: config::ConfigError naming the file, the entry and the
// setting), prepares those this batch makes runs of, then runs them on
// `options.jobs` threads. An error in a run (a full disk) is rethrown once the
// others have ended; the runs that ended keep their run.json.
BatchResult run_batch(const std::vector<BatchRun>& plan, const BatchOptions& options);

} // namespace hemuro::runtime
