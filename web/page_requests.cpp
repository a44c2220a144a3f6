#include "web/page_requests.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hemuro::web {

namespace {

using nlohmann::json;

// The body as a JSON object, or why not.
std::variant<json, BadRequest> object_of(std::string_view body) {
  if (body.size() > max_request_body)
    return BadRequest{"the request body is larger than " + std::to_string(max_request_body) + " bytes"};
  json j = json::parse(body.begin(), body.end(), nullptr, false);
  if (j.is_discarded()) return BadRequest{"the request body is not JSON"};
  if (!j.is_object()) return BadRequest{"the request body must be a JSON object"};
  return j;
}

std::variant<std::string, BadRequest> text_field(const json& j, const char* name) {
  if (!j.contains(name)) return BadRequest{std::string("'") + name + "' is missing"};
  const json& v = j.at(name);
  if (!v.is_string() || v.get_ref<const std::string&>().empty())
    return BadRequest{std::string("'") + name + "' must be a non-empty string"};
  return v.get<std::string>();
}

std::string listed(const auto& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::optional<BadRequest> check_owner(const std::string& owner, const Scene& scene) {
  if (std::find(scene.owners.begin(), scene.owners.end(), owner) != scene.owners.end()) return std::nullopt;
  return BadRequest{"'owner': no mission owner named '" + owner + "' (owners: " + listed(scene.owners) + ")"};
}

} // namespace

std::variant<AddMission, BadRequest> parse_add_mission(std::string_view body, const Scene& scene) {
  auto parsed = object_of(body);
  if (auto* bad = std::get_if<BadRequest>(&parsed)) return *bad;
  const json& j = std::get<json>(parsed);
  AddMission add;

  auto task = text_field(j, "task");
  if (auto* bad = std::get_if<BadRequest>(&task)) return *bad;
  add.spec.offer.task = std::get<std::string>(task);
  const auto known = scene.tasks.find(add.spec.offer.task);
  if (known == scene.tasks.end()) {
    std::vector<std::string> tasks;
    for (const auto& [name, counts] : scene.tasks) tasks.push_back(name);
    if (scene.internal_tasks.count(add.spec.offer.task))
      return BadRequest{"'task': '" + add.spec.offer.task + "' is one the robots run of their own accord (charging, "
                        "an emergency landing), not a mission (tasks: " + listed(tasks) + ")"};
    return BadRequest{"'task': no robot of this run can do '" + add.spec.offer.task + "' (tasks: " + listed(tasks) + ")"};
  }

  if (!j.contains("goals") || !j["goals"].is_array() || j["goals"].empty())
    return BadRequest{"'goals' must be a non-empty array of named positions"};
  for (const auto& g : j["goals"]) {
    if (!g.is_string()) return BadRequest{"'goals': every goal must be the name of a position"};
    const auto& name = g.get_ref<const std::string&>();
    const auto at = scene.positions.find(name);
    if (at == scene.positions.end()) return BadRequest{"'goals': no position named '" + name + "'"};
    add.spec.offer.goals.push_back({name, at->second});
  }
  if (!known->second.count(add.spec.offer.goals.size())) {
    std::vector<std::string> counts;
    for (auto n : known->second) counts.push_back(std::to_string(n));
    return BadRequest{"'goals': task '" + add.spec.offer.task + "' needs " + listed(counts) + " goal(s), got " +
                      std::to_string(add.spec.offer.goals.size())};
  }

  if (!j.contains("deadline") || !j["deadline"].is_number())
    return BadRequest{"'deadline' must be a number of seconds"};
  const double deadline = j["deadline"].get<double>();
  if (!std::isfinite(deadline) || deadline < min_deadline || deadline > max_deadline)
    return BadRequest{"'deadline' must be from " + std::to_string(static_cast<long>(min_deadline)) + " to " +
                      std::to_string(static_cast<long>(max_deadline)) + " s (got " + j["deadline"].dump() + ")"};
  add.spec.offer.deadline = deadline;

  auto owner = text_field(j, "owner");
  if (auto* bad = std::get_if<BadRequest>(&owner)) return *bad;
  add.owner = std::get<std::string>(owner);
  if (auto bad = check_owner(add.owner, scene)) return *bad;
  return add;
}

std::variant<CancelMission, BadRequest> parse_cancel_mission(std::string_view body, const Scene& scene) {
  auto parsed = object_of(body);
  if (auto* bad = std::get_if<BadRequest>(&parsed)) return *bad;
  const json& j = std::get<json>(parsed);
  auto owner = text_field(j, "owner");
  if (auto* bad = std::get_if<BadRequest>(&owner)) return *bad;
  auto mission = text_field(j, "mission");
  if (auto* bad = std::get_if<BadRequest>(&mission)) return *bad;
  CancelMission cancel{std::get<std::string>(owner), std::get<std::string>(mission)};
  if (auto bad = check_owner(cancel.owner, scene)) return *bad;
  if (cancel.mission.size() > 64) return BadRequest{"'mission': an id is at most 64 characters"};
  return cancel;
}

std::variant<SetPaused, BadRequest> parse_set_paused(std::string_view body) {
  auto parsed = object_of(body);
  if (auto* bad = std::get_if<BadRequest>(&parsed)) return *bad;
  const json& j = std::get<json>(parsed);
  if (!j.contains("paused") || !j["paused"].is_boolean()) return BadRequest{"'paused' must be true or false"};
  return SetPaused{j["paused"].get<bool>()};
}

} // namespace hemuro::web
