#pragma once
// When a robot must go charging (thesis 4.1.5.1, the original's rule in
// consistent units): its level is at or below the low threshold, or the
// energy to reach the nearest available charger plus what the current
// mission still needs exceeds the level; and, with calibrated estimates, when
// an idle robot declined work because it would have ended below the low
// threshold (it charges between missions, not in the middle of the next one).
// All quantities in battery %.

#include <string_view>

namespace hemuro::planning {

struct BatteryRule {
  double low_threshold = 30.0; // [%]
};

enum class BatteryVerdict {
  ok,
  low,           // level <= low threshold
  cannot_finish, // reach + remaining > level: finishing the mission would strand the robot
  short_for_work  // idle, it declined work of `wanted` that would have taken it to the low threshold
};

constexpr std::string_view to_string(BatteryVerdict v) {
  switch (v) {
    case BatteryVerdict::ok: return "ok";
    case BatteryVerdict::low: return "low";
    case BatteryVerdict::cannot_finish: return "cannot_finish";
    case BatteryVerdict::short_for_work: return "short_for_work";
  }
  return "?";
}

// level, reach_cost (energy to the nearest available spot), remaining_cost
// (energy the running mission still needs, 0 when idle) and wanted (work an idle
// robot declined for its battery, 0: none) are in battery %.
BatteryVerdict check_battery(double level, double reach_cost, double remaining_cost, const BatteryRule& rule,
                             double wanted = 0.0);

} // namespace hemuro::planning
