#pragma once
// `hemuro compare`: one scenario (with its parameter settings) under several
// allocators and seeds, as a batch, beside the exact baseline of its missions
// (schedule_bound.hpp, solved by the MILP of optimize/): per allocator, the
// makespan, energy, idle time, redirections and messages, and the gap of its
// median makespan to the optimum or proven lower bound.

#include "config/parameters.hpp"
#include "planning/schedule_problem.hpp"
#include "runtime/batch.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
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
  std::function<void(const BatchRunResult&)> after_run;  // as BatchOptions::after_run (a run's own report)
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

struct CompareResult {
  std::vector<CompareRow> rows;                  // in the order of the allocators
  planning::SolvedSchedule exact;                // the baseline: best schedule, bound, proven optimal
  BatchResult batch;
};

CompareResult compare_allocators(const std::string& scenario_file, const CompareOptions& options);

} // namespace hemuro::runtime
