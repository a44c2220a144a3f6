#pragma once
// Task decomposition (thesis Algorithm 1): a decomposable task and its goals
// become a sequence of atomic steps for one robot model, then the sequence is
// checked for consistency. Pure functions; errors are values with a reason.

#include "planning/position.hpp"
#include "planning/robot_model.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::planning {

struct Goal {
  std::string name;   // named position, e.g. "Room01" ("" for a raw position)
  Position position;  // world frame [m]
};

struct TaskRequest {
  std::string task;          // decomposable task name
  std::vector<Goal> goals;   // consumed in order by the goal-consuming steps
};

struct AtomicStep {
  AtomicTaskSpec spec;       // the model's atomic task this step runs
  std::optional<Goal> goal;  // drive/fly: its goal; fly_home: the robot's base
  double altitude = 0.0;     // take_off: target height above the floor [m]
};

struct Plan {
  std::string task;
  std::vector<AtomicStep> steps;
};

struct DecompositionError {
  std::string reason;
};

// Number of goals the task's decomposition consumes for this model.
std::size_t goals_needed(const RobotModel& model, const DecompositionSpec& spec);

// Static check of a declared decomposition: every step names an atomic task of
// the model, actions come in a physically possible order (arm before takeOff,
// flight only while airborne, charge and disarm only landed, no flight for a
// UGV) and the sequence ends on the ground. Returns the reason it fails.
std::optional<std::string> check_consistency(const RobotModel& model, const DecompositionSpec& spec);

// A UAV's internal landing: fly to the goal, land, disarm. The model's task of this name, or, where the
// model declares none, one made of its first fly, land and disarm atomic tasks. A drone that must come
// down (its mission ended in the air, it restarted in the air, its charging spot is out of reach) runs it.
inline constexpr const char* land_at_task = "landAt";
std::optional<DecompositionSpec> landing_spec(const RobotModel& model);

// The model's sequence for `task`, entered from the robot's state: an airborne robot enters a task that
// starts on the ground after its take-off (the arm and take-off it already did), or lands and disarms
// first where the task needs the ground before it flies; a landed robot skips a task's opening landing
// (an emergency landing on the ground is done at once).
std::optional<std::string> adapt_to_state(const RobotModel& model, DecompositionSpec& spec, bool airborne);

// A UAV's charging sequence when it stands on its spot already (landed, within the model's arrival
// tolerance of the goal it would fly to before charging) begins with the charge step: it does not arm,
// take off and land where it is (a UGV's drive of 0 m costs nothing: its sequence is left as it is).
void start_at_the_spot(const RobotModel& model, Plan& plan, const Position& here, bool airborne);

// Algorithm 1: find the model's sequence for the task, bind goals, check.
// `base` is where goToBasis returns; `airborne` is the robot's state now.
std::variant<Plan, DecompositionError> decompose(const RobotModel& model, const TaskRequest& request,
                                                 const Position& base, bool airborne = false);

} // namespace hemuro::planning
