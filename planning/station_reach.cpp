#include "planning/station_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hemuro::planning {

double reach_energy(const RobotModel& model, const Plan& plan, const StartState& start,
                    const std::vector<LegLength>& lengths) {
  const Estimate est = estimate(model, plan, start, lengths);
  if (!est.feasible) return std::numeric_limits<double>::infinity();
  std::size_t charge = 0;
  while (charge < plan.steps.size() && plan.steps[charge].spec.action != ActionKind::charge) ++charge;
  return est.energy_between(0, charge);
}

double reach_bound(const RobotModel& model, const Plan& plan, const StartState& start) {
  std::vector<LegLength> lengths;
  for (const Leg& leg : motion_legs(plan, start))
    lengths.push_back(LegLength{true, std::hypot(leg.to.x - leg.from.x, leg.to.y - leg.from.y), {}});
  return reach_energy(model, plan, start, lengths);
}

std::vector<std::size_t> stations_to_price_first(const std::vector<double>& bounds) {
  std::vector<std::size_t> order(bounds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::size_t first = std::min(kStationsPricedFirst, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(first), order.end(),
                    [&](std::size_t a, std::size_t b) { return bounds[a] < bounds[b] || (bounds[a] == bounds[b] && a < b); });
  order.resize(first);
  std::sort(order.begin(), order.end());
  return order;
}

std::vector<std::size_t> stations_to_price_next(const std::vector<double>& bounds, const std::vector<bool>& priced,
                                                double best) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < bounds.size(); ++i)
    if (!priced[i] && bounds[i] < best) out.push_back(i);
  return out;
}

} // namespace hemuro::planning
