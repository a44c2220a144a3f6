#pragma once
// What a batch keeps of one finished run: who it is and the figures of table.csv and of the batch's
// reports, small enough to hold for every run of a large sweep. A run's folder holds it as run.json,
// written last (after every other file of the run) through a rename, so a folder whose run.json is
// whole and names the same run is a complete run: what `hemuro batch --resume` skips and what
// `--merge` reads (docs/design.md, "Batches on many machines").

#include "config/parameters.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::runtime {

struct RunRecord {
  std::size_t index = 0;                  // in the plan, from 0
  std::string identity;                   // run_identity(): version, scenario files, values, seed
  std::string folder;                     // relative to the batch's folder (`runs/007_...`), generic form
  std::string scenario;                   // its name
  config::ParameterSettings settings;     // the sweep's values
  std::vector<std::pair<std::string, std::string>> parameters;  // every declared one, its value, declaration order
  std::uint64_t seed = 0;
  std::size_t robots = 0;

  std::string end_reason;
  double makespan_s = 0.0;                // simulated
  std::optional<double> reference_makespan_s;  // a published result for its configuration (the thesis's)
  std::string reference;
  std::size_t missions = 0, completed = 0, failed = 0, lost = 0, unfinished = 0;
  std::uint64_t reallocations = 0;
  std::map<std::string, std::uint64_t> reallocations_by_reason;
  std::uint64_t charging_requests = 0, charging_completed = 0;
  std::uint64_t collisions_robot_world = 0, collisions_robot_robot = 0;
  std::optional<double> energy_used_pct;  // all robots, from its history when it kept one
  double distance_m = 0.0;
  double idle_share = 0.0;                // of the fleet's time up to the makespan, not executing a mission
  std::uint64_t messages = 0;
  double wall_s = 0.0;                    // the only figures that depend on the machine
  double realtime_factor = 0.0;
};

// The record of a run that has just ended.
RunRecord make_record(std::size_t index, std::string identity, std::filesystem::path folder, const PreparedRun& prepared,
                      const config::ParameterSettings& settings, std::uint64_t seed, const RunResult& result);

std::string record_json(const RunRecord& record);
// None for text that is not a whole record.
std::optional<RunRecord> parse_record(const std::string& text);

// <run folder>/run.json.
std::filesystem::path record_file(const std::filesystem::path& run_folder);
// Written through a temporary file and a rename (runtime::write_output); throws storage::OutputError naming
// the file and the cause when it cannot.
void write_record(const std::filesystem::path& run_folder, const RunRecord& record);
// None when the folder holds no whole run.json.
std::optional<RunRecord> read_record(const std::filesystem::path& run_folder);

} // namespace hemuro::runtime
