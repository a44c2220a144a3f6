#include "planning/path_oracle.hpp"

namespace hemuro::planning {

std::optional<std::vector<LegLength>> oracle_lengths(const PathOracle& oracle, const std::vector<Leg>& legs) {
  std::vector<LegLength> out;
  out.reserve(legs.size());
  for (const auto& leg : legs) {
    auto l = oracle.length(leg);
    if (!l) return std::nullopt;
    out.push_back(std::move(*l));
  }
  return out;
}

} // namespace hemuro::planning
