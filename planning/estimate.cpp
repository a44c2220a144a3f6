#include "planning/estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hemuro::planning {

namespace {

// Where the robot is and whether it flies, walked through the plan.
struct Walk {
  Position at;
  double floor_z = 0.0;
  bool airborne = false;

  explicit Walk(const StartState& s) : at(s.position), floor_z(s.position.z), airborne(s.airborne) {}

  Position target_of(const AtomicStep& step) const {
    Position to = step.goal ? step.goal->position : at;
    if (airborne) to.z = at.z;  // flights keep their altitude; take_off/land change it
    return to;
  }
};

double travel_time(double length, double speed) { return speed > 0 ? length / speed : 0.0; }

} // namespace

double Estimate::energy_between(std::size_t from, std::size_t to) const {
  double sum = 0.0;
  for (std::size_t i = from; i < std::min(to, steps.size()); ++i) sum += steps[i].energy;
  return sum;
}

std::vector<Leg> motion_legs(const Plan& plan, const StartState& start) {
  std::vector<Leg> legs;
  Walk walk{start};
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    switch (step.spec.action) {
      case ActionKind::drive:
      case ActionKind::fly:
      case ActionKind::fly_home:
      case ActionKind::drive_home: {
        Position to = walk.target_of(step);
        legs.push_back(Leg{i, walk.at, to, walk.airborne});
        walk.at = to;
        if (!walk.airborne) walk.floor_z = to.z;
        break;
      }
      case ActionKind::take_off:
        walk.at.z = walk.floor_z + step.altitude;
        walk.airborne = true;
        break;
      case ActionKind::land:
        walk.at.z = walk.floor_z;
        walk.airborne = false;
        break;
      default:
        break;
    }
  }
  return legs;
}

std::vector<LegLength> straight_line_lengths(const std::vector<Leg>& legs) {
  std::vector<LegLength> out;
  out.reserve(legs.size());
  for (const auto& leg : legs) out.push_back(LegLength{true, distance(leg.from, leg.to), {}});
  return out;
}

Estimate estimate(const RobotModel& model, const Plan& plan, const StartState& start,
                  const std::vector<LegLength>& lengths) {
  Estimate est;
  est.steps.resize(plan.steps.size());
  Walk walk{start};
  std::size_t leg = 0;
  double battery = start.battery;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const auto& step = plan.steps[i];
    const auto& spec = step.spec;
    StepEstimate& e = est.steps[i];
    bool airborne_during = walk.airborne;
    e.energy = spec.cost;
    e.duration = spec.duration;
    switch (spec.action) {
      case ActionKind::drive:
      case ActionKind::fly:
      case ActionKind::fly_home:
      case ActionKind::drive_home: {
        if (leg >= lengths.size()) throw std::invalid_argument("estimate: fewer leg lengths than motion legs");
        const LegLength& l = lengths[leg++];
        if (!l.reachable && est.feasible) {
          est.feasible = false;
          est.reason = "step " + std::to_string(i + 1) + " '" + spec.name + "' cannot reach " +
                       (step.goal && !step.goal->name.empty() ? step.goal->name : std::string{"its goal"}) +
                       (l.reason.empty() ? "" : ": " + l.reason);
        }
        e.energy += l.length * spec.cost_per_m;
        e.duration += travel_time(l.length, spec.estimate_speed);
        Position to = walk.target_of(step);
        walk.at = to;
        if (!walk.airborne) walk.floor_z = to.z;
        break;
      }
      case ActionKind::take_off: {
        const double target = walk.floor_z + step.altitude;
        e.energy += std::abs(target - walk.at.z) * spec.cost_per_m;
        walk.at.z = target;
        walk.airborne = true;
        airborne_during = true;
        break;
      }
      case ActionKind::land:
        walk.at.z = walk.floor_z;
        walk.airborne = false;
        airborne_during = true;
        break;
      case ActionKind::charge:
        e.duration += model.battery.charge_rate > 0 ? std::max(0.0, 100.0 - battery) / model.battery.charge_rate : 0.0;
        break;
      default:
        break;
    }
    if (airborne_during) e.energy += model.battery.airborne_drain * e.duration;
    battery = spec.action == ActionKind::charge ? 100.0 : battery - e.energy;
    est.energy += e.energy;
    est.duration += e.duration;
  }
  return est;
}

RobotModel calibrated_estimates(RobotModel model) {
  const double speed = model.motion.max_speed;
  if (speed <= 0.0) return model;
  const auto& b = model.battery;
  const double per_m = (b.drive_drain_per_m < 0 ? drive_cost_per_m(model) : b.drive_drain_per_m) + b.drive_drain_per_s / speed;
  model.battery.drive_drain_per_m = b.drive_drain_per_m < 0 ? drive_cost_per_m(model) : b.drive_drain_per_m;
  for (auto& [name, spec] : model.atomic_tasks)
    if (spec.action == ActionKind::drive || spec.action == ActionKind::drive_home) {
      spec.estimate_speed = speed;
      spec.cost_per_m = per_m;
    }
  return model;
}

} // namespace hemuro::planning
