#pragma once
// The files a run writes into its output folder.

#include "history/missions.hpp"
#include "runtime/run_summary.hpp"
#include "storage/output_file.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace spdlog {
class logger;
}

namespace hemuro::runtime {

// Every output file is written whole or not at all (storage/output_file.hpp): to `<name>.partial`,
// checked, renamed into place; an error names the file and the cause (OutputError).
void write_output(const std::filesystem::path& file, std::string_view content);

// events.log in the thesis's Figure 16 format: `[SYSTEM] Log started at: <local time>`, then the
// logger actor's lines `[12.3456 s][Agent] text`. It is events.log.partial while the run goes on
// (`continued`: a resumed run appends to the one its earlier process left, after a line `[SYSTEM] Log
// resumed at: <local time>`), renamed into place by commit(), which throws OutputError naming the file
// and the cause of the first write that failed. Throws OutputError when it cannot be created.
struct EventLog {
  std::shared_ptr<spdlog::logger> logger;
  std::shared_ptr<storage::OutputStream> file;
  void commit() const;
};
EventLog open_event_log(const std::filesystem::path& file, bool continued = false);

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

// missions.csv: one row per mission.
void write_missions_csv(const std::filesystem::path& file, const std::vector<history::MissionRow>& missions);

// summary.json.
void write_summary_json(const std::filesystem::path& file, const RunSummary& summary);
std::string summary_json(const RunSummary& summary);

// history.jsonl.
void write_history_jsonl(const std::filesystem::path& file, const history::History& history);

} // namespace hemuro::runtime
