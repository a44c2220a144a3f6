#pragma once
// Data that several conversations share, with the inspect overloads that let
// CAF serialize it. Everything here is a plain value: no pointers, no
// process-local handles, so that any message can cross a network.

#include "planning/category.hpp"
#include "planning/decomposition.hpp"
#include "planning/position.hpp"

#include <caf/meta/type_name.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::planning {

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Position& x) {
  return f(caf::meta::type_name("Position"), x.x, x.y, x.z);
}

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Goal& x) {
  return f(caf::meta::type_name("Goal"), x.name, x.position);
}

} // namespace hemuro::planning

namespace hemuro::proto {

using planning::Category;
using planning::Goal;
using planning::Position;

// What an owner offers: a decomposable task, its goals and its filters.
struct MissionOffer {
  std::string mission;                 // unique id, e.g. "M07"
  std::string task;                    // decomposable task name
  std::vector<Goal> goals;             // in the order the task consumes them
  double deadline = 0.0;               // [s] relative, from the start of execution
  std::vector<Category> categories;    // empty: any
  std::vector<std::string> models;     // empty: any
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionOffer& x) {
  return f(caf::meta::type_name("MissionOffer"), x.mission, x.task, x.goals, x.deadline, x.categories, x.models);
}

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
  owner_timeout     // the owner's watchdog heard nothing past deadline + grace
};

std::string_view to_string(FailureReason r);

// A robot's own view of itself, as reported to the directory.
enum class RobotStatus : std::uint8_t {
  available,   // may bid
  reserved,    // confirmed an award, waiting for start
  executing,   // running a mission
  charging,    // running its charging sequence
  failure      // out of service (battery depleted, repeated crashes)
};

std::string_view to_string(RobotStatus s);

} // namespace hemuro::proto
