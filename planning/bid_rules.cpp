#include "planning/bid_rules.hpp"

#include "planning/number_text.hpp"

#include "planning/cost.hpp"

#include <algorithm>
#include <cstdio>

namespace hemuro::planning {

std::optional<std::string> filter_refusal(const RobotModel& model, const OfferFilter& filter) {
  if (!filter.categories.empty() &&
      std::find(filter.categories.begin(), filter.categories.end(), model.category) == filter.categories.end())
    return "category " + std::string{to_string(model.category)} + " not wanted";
  if (!filter.models.empty() && std::find(filter.models.begin(), filter.models.end(), model.name) == filter.models.end())
    return "model " + model.name + " not wanted";
  return std::nullopt;
}

BidDecision decide_bid(const Estimate& estimate, double battery, double deadline, const BidParams& params) {
  using K = RefusalKind;
  if (!estimate.feasible) return {false, estimate.reason, 0.0, 0.0, K::unreachable};
  if (battery <= params.low_battery)
    return {false, "battery " + number_text(battery) + " % is at or below the low threshold " + number_text(params.low_battery) + " %",
            0.0, 0.0, K::battery};
  const double need = std::max(estimate.energy, 1e-9);
  if (estimate.energy + params.battery_reserve > battery)
    return {false, "needs " + number_text(estimate.energy) + " % of battery, has " + number_text(battery) + " %", 0.0, need,
            K::battery};
  if (params.finish_above_low && battery - estimate.energy <= params.low_battery)
    return {false, "needs " + number_text(estimate.energy) + " % of battery: it would end at " +
                     number_text(battery - estimate.energy) + " %, at or below the low threshold " +
                     number_text(params.low_battery) + " %",
            0.0, need, K::battery};
  if (estimate.duration > deadline)
    return {false, "needs " + number_text(estimate.duration) + " s, deadline " + number_text(deadline) + " s", 0.0, 0.0,
            K::deadline};
  return {true, {}, price(estimate.energy, estimate.duration, deadline, params.alpha)};
}

} // namespace hemuro::planning
