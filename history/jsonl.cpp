#include "history/jsonl.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <ostream>

namespace hemuro::history {

using nlohmann::json;

std::string to_json_line(const Event& e) {
  json j;
  j["t"] = e.time;
  j["kind"] = to_string(e.kind);
  auto text = [&](const char* key, const std::string& v) {
    if (!v.empty()) j[key] = v;
  };
  text("mission", e.mission);
  if (e.auction) j["auction"] = e.auction;
  text("owner", e.owner);
  text("robot", e.robot);
  text("station", e.station);
  text("name", e.name);
  text("reason", e.reason);
  text("detail", e.detail);
  if (e.ok) j["ok"] = true;
  if (e.value != 0.0) j["value"] = e.value;
  if (e.position != planning::Position{}) j["position"] = {e.position.x, e.position.y, e.position.z};
  if (e.yaw != 0.0) j["yaw"] = e.yaw;
  if (e.battery >= 0.0) j["battery"] = e.battery;
  // Invalid UTF-8 in a name is replaced, never thrown at the end of a run.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Event from_json_line(const std::string& line) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    throw HistoryError(std::string{"not JSON: "} + e.what());
  }
  if (!j.is_object()) throw HistoryError("an event is a JSON object");
  Event e;
  try {
    e.time = j.at("t").get<double>();
    const auto kind = j.at("kind").get<std::string>();
    const auto parsed = parse_kind(kind);
    if (!parsed) throw HistoryError("unknown kind '" + kind + "'");
    e.kind = *parsed;
    auto text = [&](const char* key, std::string& v) {
      if (auto it = j.find(key); it != j.end()) v = it->get<std::string>();
    };
    text("mission", e.mission);
    if (auto it = j.find("auction"); it != j.end()) e.auction = it->get<std::uint32_t>();
    text("owner", e.owner);
    text("robot", e.robot);
    text("station", e.station);
    text("name", e.name);
    text("reason", e.reason);
    text("detail", e.detail);
    if (auto it = j.find("ok"); it != j.end()) e.ok = it->get<bool>();
    if (auto it = j.find("value"); it != j.end()) e.value = it->get<double>();
    if (auto it = j.find("position"); it != j.end()) {
      const auto p = it->get<std::vector<double>>();
      if (p.size() != 3) throw HistoryError("position needs [x, y, z]");
      e.position = {p[0], p[1], p[2]};
    }
    if (auto it = j.find("yaw"); it != j.end()) e.yaw = it->get<double>();
    if (auto it = j.find("battery"); it != j.end()) e.battery = it->get<double>();
  } catch (const json::exception& x) {
    throw HistoryError(std::string{"bad field: "} + x.what());
  }
  return e;
}

void write_jsonl(std::ostream& out, const History& history) {
  for (const auto& e : history) out << to_json_line(e) << '\n';
}

void write_jsonl(const std::filesystem::path& file, const History& history) {
  std::ofstream out(file);
  if (!out) throw HistoryError(file.string() + ": cannot be written");
  write_jsonl(out, history);
  if (!out) throw HistoryError(file.string() + ": write failed");
}

History read_jsonl(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw HistoryError(file.string() + ": cannot be read");
  History history;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      history.push_back(from_json_line(line));
    } catch (const HistoryError& e) {
      throw HistoryError(file.string() + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return history;
}

} // namespace hemuro::history
