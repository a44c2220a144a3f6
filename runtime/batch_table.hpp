#pragma once
// table.csv: one row per run of a batch, in plan order, from the runs' records.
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
//
// The records come from a source that visits them in plan order, once per
// pass: the batch's own, in memory, or those of merged shards, read from their
// run folders one at a time. The table is written row by row; what a pass
// keeps is the columns (or the configurations' figures), never the rows.

#include "config/parameters.hpp"
#include "runtime/run_record.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hemuro::runtime {

using RecordVisitor = std::function<void(const RunRecord&)>;
// Calls the visitor for every record in plan order; may be called more than once.
using RecordSource = std::function<void(const RecordVisitor&)>;

RecordSource records_of(const std::vector<RunRecord>& records);   // they must outlive the source

struct TableColumns {
  std::vector<std::string> parameters;  // in the order first declared
  std::set<std::string> reasons;        // of reallocations
  std::vector<std::string> names() const;
};

TableColumns table_columns(const RecordSource& records);
std::vector<std::string> table_row(const RunRecord& record, const TableColumns& columns);

// The whole table in memory (small batches, tests).
struct BatchTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};
BatchTable batch_table(const RecordSource& records);

// Streams the table into `file`: one pass for the columns, one for the rows, into `<file>.partial`,
// renamed into place once whole (storage/output_file.hpp). Throws storage::OutputError naming the file
// and the cause when it cannot be written.
void write_table_csv(const std::filesystem::path& file, const RecordSource& records);

// The runs of one configuration (a scenario with the same swept values), over its seeds.
struct BatchConfiguration {
  std::string scenario;                     // its name
  config::ParameterSettings settings;       // the swept values
  std::vector<std::size_t> runs;            // plan indices
  std::size_t missions_per_run = 0;         // of its first run
  double makespan_min = 0.0, makespan_median = 0.0, makespan_max = 0.0; // [s] simulated
  std::size_t missions = 0, completed = 0, lost = 0, unfinished = 0, failed = 0; // summed over its runs
  std::optional<double> reference_makespan_s;  // a published result for it (the thesis's)
  std::string reference;
};

// In the order of their first run.
std::vector<BatchConfiguration> batch_configurations(const RecordSource& records);

} // namespace hemuro::runtime
