#pragma once
// Which charging stations a battery check prices with planned paths. No way is shorter than the
// straight line, and a plan's energy never falls as its legs grow, so a station whose plan already
// costs more over straight lines than the best reach priced so far cannot be the nearest: a check
// prices the few stations of least such bound, then only those whose bound still beats the best it
// found (mostly none), instead of routing to every station.

#include "planning/estimate.hpp"

#include <cstddef>
#include <vector>

namespace hemuro::planning {

constexpr std::size_t kStationsPricedFirst = 3;

// The energy [battery %] `plan` spends before its first charge step, with `lengths` for its legs (one per
// motion_legs(plan, start)); +inf when it is not feasible.
double reach_energy(const RobotModel& model, const Plan& plan, const StartState& start,
                    const std::vector<LegLength>& lengths);
// The same over straight horizontal lines: never more than reach_energy with any lengths the paths have.
double reach_bound(const RobotModel& model, const Plan& plan, const StartState& start);

// The stations (indices into `bounds`) to price first: the kStationsPricedFirst of least bound, in index order.
std::vector<std::size_t> stations_to_price_first(const std::vector<double>& bounds);
// Those still worth pricing once the `priced` ones gave `best`: not priced, bound below `best`, in index order.
std::vector<std::size_t> stations_to_price_next(const std::vector<double>& bounds, const std::vector<bool>& priced,
                                                double best);

} // namespace hemuro::planning
