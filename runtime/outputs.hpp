#pragma once
// The files a run writes into its output folder.

#include "history/missions.hpp"
#include "runtime/run_summary.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace spdlog {
class logger;
}

namespace hemuro::runtime {

// events.log in the thesis's Figure 16 format: `[SYSTEM] Log started at: <local time>`, then the
// logger actor's lines `[12.3456 s][Agent] text`. Throws std::runtime_error when it cannot be created.
std::shared_ptr<spdlog::logger> open_event_log(const std::filesystem::path& file);

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// missions.csv: one row per mission.
void write_missions_csv(const std::filesystem::path& file, const std::vector<history::MissionRow>& missions);

// summary.json.
void write_summary_json(const std::filesystem::path& file, const RunSummary& summary);
std::string summary_json(const RunSummary& summary);

} // namespace hemuro::runtime
