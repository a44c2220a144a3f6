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

// Algorithm 1: find the model's sequence for the task, bind goals, check.
// `base` is where goToBasis returns; `airborne` is the robot's state now.
std::variant<Plan, DecompositionError> decompose(const RobotModel& model, const TaskRequest& request,
                                                 const Position& base, bool airborne = false);

} // namespace hemuro::planning
