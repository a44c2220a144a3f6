#include "history/refusals.hpp"

#include <nlohmann/json.hpp>

namespace hemuro::history {

std::string refusals_detail(const std::vector<planning::RobotRefusal>& refusals) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : refusals)
    out.push_back({{"robot", r.robot}, {"kind", planning::to_string(r.kind)}, {"reason", r.reason}});
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::optional<std::vector<planning::RobotRefusal>> refusals_of_detail(std::string_view detail) {
  const auto j = nlohmann::json::parse(detail, nullptr, false);
  if (!j.is_array()) return std::nullopt;
  std::vector<planning::RobotRefusal> out;
  for (const auto& r : j) {
    if (!r.is_object() || !r.contains("robot") || !r["robot"].is_string() || !r.contains("kind") ||
        !r["kind"].is_string() || !r.contains("reason") || !r["reason"].is_string())
      return std::nullopt;
    auto kind = planning::parse_refusal_kind(r["kind"].get<std::string>());
    if (!kind) return std::nullopt;
    out.push_back({r["robot"].get<std::string>(), *kind, r["reason"].get<std::string>()});
  }
  return out;
}

} // namespace hemuro::history
