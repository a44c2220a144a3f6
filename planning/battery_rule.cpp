#include "planning/battery_rule.hpp"

namespace hemuro::planning {

BatteryVerdict check_battery(double level, double reach_cost, double remaining_cost, const BatteryRule& rule,
                             double wanted) {
  if (level <= rule.low_threshold) return BatteryVerdict::low;
  if (reach_cost + remaining_cost > level) return BatteryVerdict::cannot_finish;
  if (wanted > 0.0 && remaining_cost <= 0.0 && level - wanted <= rule.low_threshold) return BatteryVerdict::short_for_work;
  return BatteryVerdict::ok;
}

} // namespace hemuro::planning
