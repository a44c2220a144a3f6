#include "runtime/run_manifest.hpp"

#include "runtime/outputs.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace fs = std::filesystem;

void write_run_manifest(const fs::path& out, const RunManifest& m) {
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["settings"] = m.settings;
  if (m.seed) j["seed"] = *m.seed;
  j["realtime"] = m.realtime;
  j["pace"] = m.pace;
  j["log_level"] = m.log_level;
  j["faults"] = m.faults;
  j["drop"] = m.drop;
  j["delay"] = m.delay;
  j["duplicate"] = m.duplicate;
  j["reorder"] = m.reorder;
  j["expires_after"] = m.expires_after;
  write_output(out / "run.json", j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
}

RunManifest read_run_manifest(const fs::path& out) {
  const fs::path file = out / "run.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read (the folder holds no run that can be resumed)");
  try {
    const auto j = nlohmann::json::parse(in);
    RunManifest m;
    m.scenario = j.at("scenario").get<std::string>();
    m.settings = j.at("settings").get<std::vector<std::string>>();
    if (j.contains("seed")) m.seed = j.at("seed").get<std::uint64_t>();
    m.realtime = j.at("realtime").get<double>();
    m.pace = j.value("pace", 0.0);
    m.log_level = j.at("log_level").get<std::string>();
    m.faults = j.at("faults").get<std::vector<std::string>>();
    m.drop = j.at("drop").get<double>();
    m.delay = j.at("delay").get<double>();
    m.duplicate = j.at("duplicate").get<double>();
    m.reorder = j.at("reorder").get<double>();
    m.expires_after = j.at("expires_after").get<double>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

std::string run_held_in(const fs::path& out) {
  for (const char* what : {"run.json", "journal", "summary.json", "events.log.partial"})
    if (std::error_code ec; fs::exists(out / what, ec)) return what;
  return {};
}

} // namespace hemuro::runtime
