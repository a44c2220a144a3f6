#pragma once
// table.csv: one row per run of a batch, in plan order.
//
// Columns: run, folder, scenario, one per parameter (the union over the
// batch's scenarios, in the order first declared; empty where a scenario has
// no such parameter), seed, then the outcome: end_reason, makespan_s,
// reference_makespan_s and reference (a published result for this
// configuration, such as the thesis's), missions, completed, failed, lost,
// unfinished, reallocations, one realloc_<reason> per reason seen in the
// batch, charging_requests, charging_completed, collisions_robot_world,
// collisions_robot_robot, energy_used_pct, distance_m, wall_s,
// realtime_factor, messages.

#include "runtime/batch.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct BatchTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

BatchTable batch_table(const BatchResult& batch);

// The runs of one configuration (a scenario with the same swept values), over its seeds.
struct BatchConfiguration {
  std::string scenario;                     // its name
  config::ParameterSettings settings;       // the swept values
  std::vector<std::size_t> runs;            // indices into BatchResult::runs
  double makespan_min = 0.0, makespan_median = 0.0, makespan_max = 0.0; // [s] simulated
  std::size_t missions = 0, completed = 0, lost = 0, unfinished = 0, failed = 0; // summed over its runs
  std::optional<double> reference_makespan_s;  // a published result for it (the thesis's)
  std::string reference;
};

// In the order of their first run.
std::vector<BatchConfiguration> batch_configurations(const BatchResult& batch);

void write_csv(const std::filesystem::path& file, const BatchTable& table);

} // namespace hemuro::runtime
