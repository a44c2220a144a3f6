#include "planning/decomposition.hpp"

#include <algorithm>
#include <cmath>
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

std::optional<DecompositionSpec> landing_spec(const RobotModel& model) {
  if (auto it = model.tasks.find(land_at_task); it != model.tasks.end()) return it->second;
  if (model.category != Category::uav) return std::nullopt;
  auto first = [&](ActionKind kind) -> std::optional<std::string> {
    for (const auto& [name, spec] : model.atomic_tasks)
      if (spec.action == kind) return name;
    return std::nullopt;
  };
  const auto fly = first(ActionKind::fly), land = first(ActionKind::land), disarm = first(ActionKind::disarm);
  if (!fly || !land || !disarm) return std::nullopt;
  DecompositionSpec spec{land_at_task, {*fly, *land, *disarm}};
  spec.starts_airborne = true;
  return spec;
}

std::optional<std::string> adapt_to_state(const RobotModel& model, DecompositionSpec& spec, bool airborne) {
  if (spec.starts_airborne == airborne) return std::nullopt;
  auto action = [&](std::size_t i) {
    auto it = model.atomic_tasks.find(spec.steps[i]);
    return it == model.atomic_tasks.end() ? std::optional<ActionKind>{} : it->second.action;
  };
  if (airborne) {
    // Up already: the steps up to the first take-off are done, if they are only arming and taking off.
    std::size_t i = 0;
    while (i < spec.steps.size() && action(i) == ActionKind::arm) ++i;
    if (i < spec.steps.size() && action(i) == ActionKind::take_off) {
      spec.steps.erase(spec.steps.begin(), spec.steps.begin() + static_cast<std::ptrdiff_t>(i + 1));
    } else {
      auto land = landing_spec(model);
      if (!land || land->steps.size() < 3)
        return "task '" + spec.task + "' starts on the ground, the robot is airborne, and model '" + model.name +
               "' has no land and disarm steps to come down first";
      spec.steps.insert(spec.steps.begin(), land->steps.end() - 2, land->steps.end());
    }
  } else {
    // On the ground already: an opening landing is done.
    std::size_t i = 0;
    while (i < spec.steps.size() && action(i) == ActionKind::land) ++i;
    if (i == 0)
      return "task '" + spec.task + "' starts airborne, the robot is on the ground";
    spec.steps.erase(spec.steps.begin(), spec.steps.begin() + static_cast<std::ptrdiff_t>(i));
  }
  spec.starts_airborne = airborne;
  return std::nullopt;
}

void start_at_the_spot(const RobotModel& model, Plan& plan, const Position& here, bool airborne) {
  if (airborne || model.category != Category::uav) return;  // a UGV's drive of 0 m costs nothing
  std::size_t charge = 0;
  while (charge < plan.steps.size() && plan.steps[charge].spec.action != ActionKind::charge) ++charge;
  if (charge == 0 || charge == plan.steps.size()) return;
  const AtomicStep* last_goal = nullptr;
  for (std::size_t i = 0; i < charge; ++i)
    if (plan.steps[i].goal) last_goal = &plan.steps[i];
  if (!last_goal) return;
  const double tolerance = std::max(model.motion.arrival_tolerance, 0.3);
  if (std::hypot(last_goal->goal->position.x - here.x, last_goal->goal->position.y - here.y) > tolerance) return;
  plan.steps.erase(plan.steps.begin(), plan.steps.begin() + static_cast<std::ptrdiff_t>(charge));
}

std::variant<Plan, DecompositionError> decompose(const RobotModel& model, const TaskRequest& request,
                                                 const Position& base, bool airborne) {
  std::optional<DecompositionSpec> declared;
  if (auto found = model.tasks.find(request.task); found != model.tasks.end()) declared = found->second;
  else if (request.task == land_at_task) declared = landing_spec(model);
  if (!declared) return DecompositionError{"model '" + model.name + "' cannot do task '" + request.task + "'"};
  if (auto why = check_consistency(model, *declared)) return DecompositionError{*why};
  DecompositionSpec spec = *declared;
  if (auto why = adapt_to_state(model, spec, airborne)) return DecompositionError{*why};
  if (spec.steps != declared->steps && !spec.steps.empty())
    if (auto why = check_consistency(model, spec)) return DecompositionError{*why};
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
