#include "planning/battery_rule.hpp"

namespace hemuro::planning {

BatteryVerdict check_battery(double level, double reach_cost, double remaining_cost, const BatteryRule& rule) {
  if (level <= rule.low_threshold) return BatteryVerdict::low;
  if (reach_cost + remaining_cost > level) return BatteryVerdict::cannot_finish;
  return BatteryVerdict::ok;
}

} // namespace hemuro::planning
