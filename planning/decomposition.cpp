#include "planning/decomposition.hpp"

#include <sstream>

namespace hemuro::planning {

namespace {

struct FlightState {
  bool armed = false;
  bool airborne = false;
};

// Applies one action to the state; returns why it cannot run there.
std::optional<std::string> apply(ActionKind action, Category category, FlightState& s) {
  const bool flies = action == ActionKind::take_off || action == ActionKind::fly ||
                     action == ActionKind::fly_home || action == ActionKind::land;
  if (flies && category != Category::uav) return std::string{"is a flight step, but the model is not a UAV"};
  switch (action) {
    case ActionKind::arm:
      if (s.armed) return std::string{"arms motors that are already armed"};
      s.armed = true;
      break;
    case ActionKind::disarm:
      if (s.airborne) return std::string{"disarms while airborne"};
      s.armed = false;
      break;
    case ActionKind::take_off:
      if (!s.armed) return std::string{"takes off before arm"};
      if (s.airborne) return std::string{"takes off while already airborne"};
      s.airborne = true;
      break;
    case ActionKind::fly:
    case ActionKind::fly_home:
      if (!s.airborne) return std::string{"flies before takeOff"};
      break;
    case ActionKind::land:
      if (!s.airborne) return std::string{"lands while not airborne"};
      s.airborne = false;
      break;
    case ActionKind::drive:
    case ActionKind::drive_home:
      if (s.airborne) return std::string{"drives while airborne"};
      break;
    case ActionKind::charge:
      if (s.airborne) return std::string{"charges while airborne"};
      break;
    case ActionKind::timed:
      break;
  }
  return std::nullopt;
}

} // namespace

std::size_t goals_needed(const RobotModel& model, const DecompositionSpec& spec) {
  std::size_t n = 0;
  for (const auto& name : spec.steps) {
    auto it = model.atomic_tasks.find(name);
    if (it != model.atomic_tasks.end() && consumes_goal(it->second.action)) ++n;
  }
  return n;
}

std::optional<std::string> check_consistency(const RobotModel& model, const DecompositionSpec& spec) {
  if (spec.steps.empty()) return "task '" + spec.task + "' has no steps";
  if (spec.starts_airborne && model.category != Category::uav)
    return "task '" + spec.task + "' starts airborne, but the model is not a UAV";
  FlightState state{spec.starts_airborne, spec.starts_airborne};
  for (std::size_t i = 0; i < spec.steps.size(); ++i) {
    const auto& name = spec.steps[i];
    auto it = model.atomic_tasks.find(name);
    if (it == model.atomic_tasks.end())
      return "task '" + spec.task + "' step " + std::to_string(i + 1) + " '" + name +
             "' is not an atomic task of model '" + model.name + "'";
    if (auto why = apply(it->second.action, model.category, state))
      return "task '" + spec.task + "' step " + std::to_string(i + 1) + " '" + name + "' " + *why;
  }
  if (state.airborne) return "task '" + spec.task + "' ends airborne (add a land step)";
  return std::nullopt;
}

std::variant<Plan, DecompositionError> decompose(const RobotModel& model, const TaskRequest& request,
                                                 const Position& base, bool airborne) {
  auto found = model.tasks.find(request.task);
  if (found == model.tasks.end())
    return DecompositionError{"model '" + model.name + "' cannot do task '" + request.task + "'"};
  const DecompositionSpec& spec = found->second;
  if (auto why = check_consistency(model, spec)) return DecompositionError{*why};
  if (spec.starts_airborne != airborne)
    return DecompositionError{"task '" + request.task + "' starts " + (spec.starts_airborne ? "airborne" : "on the ground") +
                              ", the robot is " + (airborne ? "airborne" : "on the ground")};
  const std::size_t needed = goals_needed(model, spec);
  if (request.goals.size() != needed) {
    std::ostringstream os;
    os << "task '" << request.task << "' needs " << needed << " goal" << (needed == 1 ? "" : "s") << " for model '"
       << model.name << "', got " << request.goals.size();
    return DecompositionError{os.str()};
  }
  Plan plan{request.task, {}};
  plan.steps.reserve(spec.steps.size());
  std::size_t next_goal = 0;
  for (const auto& name : spec.steps) {
    AtomicStep step{model.atomic_tasks.at(name), std::nullopt, 0.0};
    if (consumes_goal(step.spec.action)) step.goal = request.goals[next_goal++];
    if (goes_home(step.spec.action)) step.goal = Goal{"base", base};
    if (step.spec.action == ActionKind::take_off)
      step.altitude = step.spec.altitude > 0 ? step.spec.altitude : model.motion.cruise_altitude;
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

} // namespace hemuro::planning
