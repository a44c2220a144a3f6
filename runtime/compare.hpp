#pragma once
// `hemuro compare`: one scenario (with its parameter settings) under several
// allocators and seeds, as a batch, beside the exact baseline of its missions
// (schedule_bound.hpp, solved by the MILP of optimize/): per allocator, the
// makespan, energy, idle time, redirections and messages, and the gap of its
// median makespan to the optimum or proven lower bound.
//
// As a shard (CompareOptions::shard), the first shard also solves the baseline
// and keeps it as shards/1-of-N/baseline.json, for `hemuro batch --merge`.

#include "config/parameters.hpp"
#include "planning/schedule_problem.hpp"
#include "runtime/batch.hpp"
#include "runtime/batch_table.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct CompareOptions {
  std::vector<std::string> allocators;           // values of the scenario's `allocator`
  std::vector<std::uint64_t> seeds;              // empty: the scenario's seed
  config::ParameterSettings settings;            // the scenario's other parameters
  unsigned jobs = 0;
  std::filesystem::path out_dir;                 // the batch's runs (energy needs their histories)
  double milp_time_limit_s = 20.0;
  std::optional<Shard> shard;                    // as BatchOptions
  bool resume = false;
  std::function<void(const BatchRunResult&)> after_run;  // as BatchOptions::after_run (a run's own report)
  std::function<void(const BatchProgress&)> on_progress;
  std::function<void(std::size_t robots, std::size_t missions)> before_baseline;  // the solve may take a while
};

struct CompareRow {
  std::string allocator;
  std::size_t runs = 0, complete_runs = 0;       // complete: every mission done
  double makespan_median = 0.0, makespan_min = 0.0, makespan_max = 0.0;  // [s]
  double energy_median = 0.0;                    // [battery %] all robots
  double idle_share = 0.0;                       // median share of robot time not executing a mission
  double redirections = 0.0;                     // mean mid-mission redirections to charge per run
  double messages_median = 0.0;
  double gap = 0.0;                              // makespan_median / the bound (1 = optimal)
};

// The exact baseline of the scenario's missions.
struct Baseline {
  planning::SolvedSchedule exact;                // best schedule (its makespan), bound, proven optimal
  std::size_t robots = 0, missions = 0;
  double bound() const { return exact.optimal ? exact.best.makespan : exact.lower_bound; }
};

struct CompareResult {
  std::vector<CompareRow> rows;                  // in the order of the allocators (none for a shard)
  std::optional<Baseline> baseline;              // none for a shard other than the first
  BatchResult batch;
};

CompareResult compare_allocators(const std::string& scenario_file, const CompareOptions& options);

// The rows of the allocators from the runs' records (a compare's, or its merged shards').
std::vector<CompareRow> compare_rows(const std::vector<std::string>& allocators, const RecordSource& records,
                                     double bound);

// <shard folder>/baseline.json. write throws std::runtime_error naming the file, read MergeError-like
// std::runtime_error when it is missing or damaged.
void write_baseline(const std::filesystem::path& shard_folder, const Baseline& baseline);
Baseline read_baseline(const std::filesystem::path& shard_folder);

} // namespace hemuro::runtime
