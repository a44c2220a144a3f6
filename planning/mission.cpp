#include "planning/mission.hpp"

#include <algorithm>
#include <array>

namespace hemuro::planning {

bool offer_admits(const MissionOffer& offer, const Candidate& robot) {
  if (!offer.categories.empty() &&
      std::find(offer.categories.begin(), offer.categories.end(), robot.category) == offer.categories.end())
    return false;
  return offer.models.empty() || std::find(offer.models.begin(), offer.models.end(), robot.model) != offer.models.end();
}

namespace {
constexpr std::array<std::string_view, 12> reason_names{
  "low_battery", "timeout",          "failure",       "unreachable", "stuck",    "preempted",
  "cancelled",   "executor_lost",    "battery_depleted", "owner_timeout", "restarted", "no_start"};
}

std::string_view to_string(FailureReason r) {
  const auto i = static_cast<std::size_t>(r);
  return i < reason_names.size() ? reason_names[i] : "?";
}

std::optional<FailureReason> parse_failure_reason(std::string_view text) {
  for (std::size_t i = 0; i < reason_names.size(); ++i)
    if (reason_names[i] == text) return static_cast<FailureReason>(i);
  return std::nullopt;
}

} // namespace hemuro::planning

namespace hemuro::planning {

bool is_mission_failure_reason(std::string_view reason) {
  return reason == absolute_deadline || reason == retry_limit || reason == no_capable_robot || reason == unallocated ||
         reason == journal_damaged;
}

} // namespace hemuro::planning
