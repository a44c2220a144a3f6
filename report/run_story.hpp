#pragma once
// What a run's report shows, read off its history (history.jsonl), its
// mission rows and its summary: each robot's executions and their steps,
// charging, redirections, battery levels and driven paths over time.

#include "config/scenario.hpp"
#include "history/event.hpp"
#include "planning/position.hpp"
#include "planning/refusal.hpp"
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

// One robot running one mission (or a task of its own: its trip to charge, an emergency landing),
// from start to end.
struct Execution {
  std::string robot;
  std::string mission;        // a mission's id; for the robot's own task, its request ("Thor#1")
  double start = 0.0, end = 0.0;  // [s]
  bool completed = false;     // a mission run to its end (never true for the robot's own task)
  std::string outcome;        // the reason it ended otherwise (low_battery, timeout, ...); "running" at the stop
  std::vector<Step> steps;    // empty when the history does not have them
  std::string kind = "mission";  // mission | charging | emergency (the robot's own tasks)
  bool ok = false;            // it ended well (a mission completed, a charging trip done)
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

// Two robots closer than they should be (history's near_miss), at the closest.
struct NearMiss {
  std::string robot, other;
  std::string where;          // air | ground
  double distance = 0.0;      // [m]
  double time = 0.0;          // [s]
};

// A robot held up by a place another robot held (history's place_waited).
struct PlaceWait {
  std::string robot, place, holder;
  double start = 0.0, end = 0.0;  // [s]
};

// Why a mission waited: the robots' latest refusals (history's mission_unallocated), the last said.
struct Waiting {
  double time = 0.0;          // [s]
  std::uint32_t rounds = 0;   // rounds in a row without a bid
  std::vector<planning::RobotRefusal> refusals;
  std::string text;           // the event's detail when it could not be read as refusals
};

// "Thor: unreachable (step 1 'moveBaseGoal' cannot reach Room01); Zeus: busy (...)".
std::string describe(const Waiting& waiting);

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
  double end_time = 0.0;                    // [s] the last thing a robot or a mission did: where the charts end
  double stopped_at = 0.0;                  // [s] when the run stopped (max_time for a run that hit it)
  std::vector<RobotStory> robots;           // in scenario order
  std::vector<Execution> executions;        // by start time
  std::vector<Charging> charging;
  std::vector<Redirection> redirections;
  std::map<std::string, std::size_t> charging_requests;  // by robot
  std::vector<NearMiss> near_misses;
  std::vector<PlaceWait> place_waits;
  std::map<std::string, Waiting> waiting;   // by mission: the last word on why it waited
  std::vector<std::string> added;           // missions booked that the scenario did not declare (steered in)
  std::vector<std::string> cancelled;       // missions cancelled
};

// `history` may be empty (no recorder): executions then come from the mission
// rows (each mission's last execution, without its steps) and the battery and
// paths stay empty.
RunStory story_of(const config::Scenario& scenario, const runtime::RunResult& result, const history::History& history);

} // namespace hemuro::report
