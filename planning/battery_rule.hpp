#pragma once
// When a robot must go charging (thesis 4.1.5.1, the original's rule in
// consistent units): its level is at or below the low threshold, or the
// energy to reach the nearest available charger plus what the current
// mission still needs exceeds the level. All quantities in battery %.

#include <string_view>

namespace hemuro::planning {

struct BatteryRule {
  double low_threshold = 30.0; // [%]
};

enum class BatteryVerdict {
  ok,
  low,           // level <= low threshold
  cannot_finish  // reach + remaining > level: finishing the mission would strand the robot
};

constexpr std::string_view to_string(BatteryVerdict v) {
  switch (v) {
    case BatteryVerdict::ok: return "ok";
    case BatteryVerdict::low: return "low";
    case BatteryVerdict::cannot_finish: return "cannot_finish";
  }
  return "?";
}

// level, reach_cost (energy to the nearest available spot) and remaining_cost
// (energy the running mission still needs, 0 when idle) are in battery %.
BatteryVerdict check_battery(double level, double reach_cost, double remaining_cost, const BatteryRule& rule);

} // namespace hemuro::planning
