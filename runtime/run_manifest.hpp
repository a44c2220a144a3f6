#pragma once
// OUT/run.json: what a run was started with (the scenario file, its settings, seed, clock and faults),
// written when it starts, so that `hemuro run --resume OUT` continues it as it was started. Its
// presence, or a journal folder, summary.json or a partial events.log, is what says that a folder
// holds a run.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct RunManifest {
  std::string scenario;                 // absolute
  std::vector<std::string> settings;    // --set name=value
  std::optional<std::uint64_t> seed;    // none: the scenario's
  double realtime = 0.0;                // 0: virtual time
  double pace = 0.0;
  std::string log_level = "info";
  std::vector<std::string> faults;      // --fault texts
  double drop = 0.0, delay = 0.0, duplicate = 0.0, reorder = 0.0;
  double expires_after = 0.0;
};

void write_run_manifest(const std::filesystem::path& out_dir, const RunManifest& manifest);
// Throws std::runtime_error naming the file and what is wrong.
RunManifest read_run_manifest(const std::filesystem::path& out_dir);

// What in `out_dir` says it holds a run ("" when nothing does).
std::string run_held_in(const std::filesystem::path& out_dir);

} // namespace hemuro::runtime
