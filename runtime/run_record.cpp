#include "runtime/run_record.hpp"

#include "config/reference_results.hpp"
#include "history/figures.hpp"
#include "runtime/outputs.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

using nlohmann::json;

// The share of the fleet's time up to the makespan that no robot spent executing a mission.
double idle_share(const RunResult& r, std::size_t robots) {
  const double span = r.summary.makespan_s;
  if (span <= 0 || robots == 0) return 0.0;
  double busy = 0.0;
  for (const auto& m : r.missions)
    if (m.actual > 0) busy += m.actual;
  return std::clamp(1.0 - busy / (span * static_cast<double>(robots)), 0.0, 1.0);
}

constexpr int record_format = 1;

} // namespace

RunRecord make_record(std::size_t index, std::string identity, std::filesystem::path folder, const PreparedRun& prepared,
                      const config::ParameterSettings& settings, std::uint64_t seed, const RunResult& result) {
  const auto& s = result.summary;
  const auto& scenario = prepared.scenario;
  RunRecord r;
  r.index = index;
  r.identity = std::move(identity);
  r.folder = folder.generic_string();
  r.scenario = scenario.name;
  r.settings = settings;
  for (const auto& p : scenario.parameters) r.parameters.emplace_back(p.decl.name, p.value);
  r.seed = seed;
  r.robots = scenario.robots.size();
  r.end_reason = s.end_reason;
  r.makespan_s = s.makespan_s;
  if (const auto* ref = config::matching_reference(scenario.references, scenario.parameters)) {
    r.reference_makespan_s = ref->makespan_s;
    r.reference = ref->source;
  }
  r.missions = s.missions_declared;
  r.completed = s.missions_completed;
  r.failed = s.missions_failed;
  r.lost = s.missions_lost;
  r.unfinished = s.missions_unfinished;
  r.reallocations = s.reallocations;
  r.reallocations_by_reason = s.reallocations_by_reason;
  r.charging_requests = s.charging_requests;
  r.charging_completed = s.charging_completed;
  r.collisions_robot_world = s.collisions_robot_world;
  r.collisions_robot_robot = s.collisions_robot_robot;
  if (!result.history.empty()) {
    double total = 0.0;
    for (const auto& [robot, used] : history::energy_used(result.history)) total += used;
    r.energy_used_pct = total;
  }
  for (const auto& [robot, figures] : s.robots) r.distance_m += figures.distance_m;
  r.idle_share = idle_share(result, r.robots);
  r.messages = s.messages;
  r.wall_s = s.wall_s;
  r.realtime_factor = s.realtime_factor;
  return r;
}

std::string record_json(const RunRecord& r) {
  json j;
  j["format"] = record_format;
  j["run"] = r.index + 1;
  j["identity"] = r.identity;
  j["folder"] = r.folder;
  j["scenario"] = r.scenario;
  j["settings"] = r.settings;
  j["parameters"] = json::array();
  for (const auto& [name, value] : r.parameters) j["parameters"].push_back({name, value});
  j["seed"] = r.seed;
  j["robots"] = r.robots;
  j["end_reason"] = r.end_reason;
  j["makespan_s"] = r.makespan_s;
  j["reference_makespan_s"] = r.reference_makespan_s ? json(*r.reference_makespan_s) : json(nullptr);
  j["reference"] = r.reference;
  j["missions"] = {r.missions, r.completed, r.failed, r.lost, r.unfinished};
  j["reallocations"] = r.reallocations;
  j["reallocations_by_reason"] = r.reallocations_by_reason;
  j["charging"] = {r.charging_requests, r.charging_completed};
  j["collisions"] = {r.collisions_robot_world, r.collisions_robot_robot};
  j["energy_used_pct"] = r.energy_used_pct ? json(*r.energy_used_pct) : json(nullptr);
  j["distance_m"] = r.distance_m;
  j["idle_share"] = r.idle_share;
  j["messages"] = r.messages;
  j["wall_s"] = r.wall_s;
  j["realtime_factor"] = r.realtime_factor;
  return j.dump() + "\n";
}

std::optional<RunRecord> parse_record(const std::string& text) {
  try {
    const json j = json::parse(text);
    if (j.at("format").get<int>() != record_format) return std::nullopt;
    RunRecord r;
    const auto run = j.at("run").get<std::size_t>();
    if (run == 0) return std::nullopt;
    r.index = run - 1;
    r.identity = j.at("identity").get<std::string>();
    r.folder = j.at("folder").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.settings = j.at("settings").get<config::ParameterSettings>();
    for (const auto& p : j.at("parameters")) r.parameters.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    r.seed = j.at("seed").get<std::uint64_t>();
    r.robots = j.at("robots").get<std::size_t>();
    r.end_reason = j.at("end_reason").get<std::string>();
    r.makespan_s = j.at("makespan_s").get<double>();
    if (!j.at("reference_makespan_s").is_null()) r.reference_makespan_s = j.at("reference_makespan_s").get<double>();
    r.reference = j.at("reference").get<std::string>();
    const auto& m = j.at("missions");
    r.missions = m.at(0), r.completed = m.at(1), r.failed = m.at(2), r.lost = m.at(3), r.unfinished = m.at(4);
    r.reallocations = j.at("reallocations").get<std::uint64_t>();
    r.reallocations_by_reason = j.at("reallocations_by_reason").get<std::map<std::string, std::uint64_t>>();
    r.charging_requests = j.at("charging").at(0), r.charging_completed = j.at("charging").at(1);
    r.collisions_robot_world = j.at("collisions").at(0), r.collisions_robot_robot = j.at("collisions").at(1);
    if (!j.at("energy_used_pct").is_null()) r.energy_used_pct = j.at("energy_used_pct").get<double>();
    r.distance_m = j.at("distance_m").get<double>();
    r.idle_share = j.at("idle_share").get<double>();
    r.messages = j.at("messages").get<std::uint64_t>();
    r.wall_s = j.at("wall_s").get<double>();
    r.realtime_factor = j.at("realtime_factor").get<double>();
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

std::filesystem::path record_file(const std::filesystem::path& run_folder) { return run_folder / "run.json"; }

void write_record(const std::filesystem::path& run_folder, const RunRecord& record) {
  write_output(record_file(run_folder), record_json(record));
}

std::optional<RunRecord> read_record(const std::filesystem::path& run_folder) {
  std::ifstream in(record_file(run_folder), std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return parse_record(text.str());
}

} // namespace hemuro::runtime
