#pragma once
// A batch's plan: every run of a sweep, in a fixed order, and the folder each run writes.

#include "config/sweep.hpp"
#include "config/parameters.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

// One run of the plan.
struct BatchRun {
  std::string scenario_file;
  config::ParameterSettings settings;  // the sweep's values for this run
  std::optional<std::uint64_t> seed;   // none: the scenario's
  double cost = 1.0;                   // expected, relative to the others (config::SweepCost); shards balance it
};

// Every combination: groups in order, then each axis's values (the first
// axis varies slowest; a group's own axes before the common ones), then the seeds.
// Throws std::invalid_argument where a cost multiplies a value that is not a number.
std::vector<BatchRun> plan_batch(const config::Sweep& sweep);

// `runs/007_hospital_robots=4_rounds=2_seed=3`: unique, sorted like the plan.
std::filesystem::path run_folder(std::size_t index, std::size_t total, const std::string& scenario,
                                 const config::ParameterSettings& settings, std::uint64_t seed);

} // namespace hemuro::runtime
