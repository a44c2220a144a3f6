#pragma once
// A mission as its owner holds it: what is offered, with its filters and
// bounds, and why a mission may leave its executor. Plain values.

#include "planning/category.hpp"
#include "planning/decomposition.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::planning {

// What an owner offers: a decomposable task, its goals and its filters.
struct MissionOffer {
  std::string mission;                 // unique id, e.g. "M07"
  std::string task;                    // decomposable task name
  std::vector<Goal> goals;             // in the order the task consumes them
  double deadline = 0.0;               // [s] relative, from the start of execution
  std::vector<Category> categories;    // empty: any
  std::vector<std::string> models;     // empty: any
};

// A mission as given to its owner (by the scenario, or submitted while the run goes on).
struct MissionSpec {
  MissionOffer offer;
  double offer_at = 0.0;       // [s] first offer
  std::string assign;          // "" = auction; else the robot it goes to directly (addTask)
  bool emergency = false;      // with assign: addEmergency
  double expires_at = 0.0;     // [s] absolute deadline; 0 = none: the mission fails when it passes
};

// A robot an owner may call: what the directory says of it.
struct Candidate {
  std::string name;
  Category category = Category::ugv;
  std::string model;
};

bool offer_admits(const MissionOffer& offer, const Candidate& robot);

// Why a mission left its executor (thesis: low battery, timeout, failure; and more).
enum class FailureReason : std::uint8_t {
  low_battery,      // the executor went charging (redirection)
  timeout,          // the relative deadline passed during execution
  failure,          // the robot could not execute a step (e.g. a module crashed)
  unreachable,      // a goal could not be reached
  stuck,            // motion made no progress
  preempted,        // an emergency took the robot
  cancelled,        // the owner withdrew it
  executor_lost,    // the executor disappeared (its actor went down)
  battery_depleted, // the battery reached 0 % on the way
  owner_timeout,    // the owner's watchdog heard nothing past deadline + grace
  restarted,        // the executor's agent restarted and lost the mission
  no_start          // the robot's reservation lapsed: no StartMission reached it in time
};

std::string_view to_string(FailureReason r);
std::optional<FailureReason> parse_failure_reason(std::string_view text);

// Why an owner gave a mission up (history's mission_failed reason): the documented list.
inline constexpr std::string_view absolute_deadline = "absolute_deadline";  // its absolute deadline passed
inline constexpr std::string_view retry_limit = "retry_limit";              // reallocated past the limit
inline constexpr std::string_view no_capable_robot = "no_capable_robot";    // no robot of the fleet can ever do it
inline constexpr std::string_view unallocated = "unallocated";              // nobody took it within the wait bound
inline constexpr std::string_view journal_damaged = "journal_damaged";  // its submission was in a damaged record
bool is_mission_failure_reason(std::string_view reason);

} // namespace hemuro::planning
