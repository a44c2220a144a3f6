#include "history/mission_goals.hpp"

#include <nlohmann/json.hpp>

namespace hemuro::history {

std::string goals_detail(const std::vector<planning::Goal>& goals) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& g : goals) out.push_back({{"name", g.name}, {"at", {g.position.x, g.position.y, g.position.z}}});
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::optional<std::vector<planning::Goal>> goals_of_detail(std::string_view detail) {
  const auto j = nlohmann::json::parse(detail, nullptr, false);
  if (!j.is_array()) return std::nullopt;
  std::vector<planning::Goal> goals;
  for (const auto& g : j) {
    if (!g.is_object() || !g.contains("name") || !g["name"].is_string() || !g.contains("at") || !g["at"].is_array() ||
        g["at"].size() != 3)
      return std::nullopt;
    planning::Goal goal;
    goal.name = g["name"].get<std::string>();
    for (const auto& v : g["at"])
      if (!v.is_number()) return std::nullopt;
    goal.position = {g["at"][0].get<double>(), g["at"][1].get<double>(), g["at"][2].get<double>()};
    goals.push_back(std::move(goal));
  }
  return goals;
}

} // namespace hemuro::history
