#pragma once
// What a run's report shows, read off its history (history.jsonl), its
// mission rows and its summary: each robot's executions and their steps,
// charging, redirections, battery levels and driven paths over time.

#include "config/scenario.hpp"
#include "history/event.hpp"
#include "planning/position.hpp"
#include "runtime/run.hpp"

#include <map>
#include <string>
#include <vector>

namespace hemuro::report {

struct Step {
  std::string name;           // the atomic task, e.g. moveBaseGoal
  std::string kind;           // travel | task | charge
  double start = 0.0, end = 0.0;  // [s] simulated
};

// One robot running one mission (or its charging sequence), from start to end.
struct Execution {
  std::string robot;
  std::string mission;
  double start = 0.0, end = 0.0;  // [s]
  bool completed = false;
  std::string outcome;        // the reason it ended otherwise (low_battery, timeout, ...)
  std::vector<Step> steps;    // empty when the history does not have them
};

struct Charging {
  std::string robot;
  std::string spot;           // "Station/Spot"
  double start = 0.0, end = 0.0;  // [s] docked
};

struct Redirection {
  std::string robot;          // who gave the mission back
  std::string mission;
  std::string reason;
  double time = 0.0;          // [s]
};

struct Sample {
  double time = 0.0;          // [s]
  double value = 0.0;
};

struct RobotStory {
  std::string name;
  std::string model;
  std::vector<Sample> battery;              // [%] over time
  std::vector<planning::Position> path;     // driven or flown, in order [m]
};

struct RunStory {
  bool from_history = false;                // false: only missions.csv and summary.json were there
  double end_time = 0.0;                    // [s] the last event or finish
  std::vector<RobotStory> robots;           // in scenario order
  std::vector<Execution> executions;        // by start time
  std::vector<Charging> charging;
  std::vector<Redirection> redirections;
  std::map<std::string, std::size_t> charging_requests;  // by robot
};

// `history` may be empty (no recorder): executions then come from the mission
// rows (each mission's last execution, without its steps) and the battery and
// paths stay empty.
RunStory story_of(const config::Scenario& scenario, const runtime::RunResult& result, const history::History& history);

} // namespace hemuro::report
