#include "planning/battery_pack.hpp"

#include <algorithm>

namespace hemuro::planning {

BatteryPack::BatteryPack(const RobotModel& model, double level)
  : spec_(model.battery), level_(std::clamp(level, 0.0, 100.0)) {
  if (spec_.drive_drain_per_m < 0) spec_.drive_drain_per_m = drive_cost_per_m(model);
}

double BatteryPack::follow(const Odometry& o) {
  const double drain_amount = std::max(0.0, o.driving_distance - last_.driving_distance) * spec_.drive_drain_per_m +
                              std::max(0.0, o.driving_time - last_.driving_time) * spec_.drive_drain_per_s +
                              std::max(0.0, o.airborne_time - last_.airborne_time) * spec_.airborne_drain;
  last_ = o;
  return drain(drain_amount);
}

double BatteryPack::drain(double amount) {
  const double taken = std::clamp(amount, 0.0, level_);
  level_ -= taken;
  return taken;
}

double BatteryPack::charge(double amount) {
  const double added = std::clamp(amount, 0.0, 100.0 - level_);
  level_ += added;
  return added;
}

} // namespace hemuro::planning
