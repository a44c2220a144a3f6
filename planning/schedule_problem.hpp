#pragma once
// The allocation with the schedule, offline: which robot does each mission so
// that the last robot finishes first (makespan), given how long each robot
// takes for each mission. An exact solver (optimize/, a MILP) sits behind
// ScheduleSolver; greedy and brute force are here. Pure.
//
// Two forms. The assignment form has one duration per robot and mission (its
// own legs and tasks, and the cheapest way the robot could come to its first
// goal); a robot's load is the sum. The routed form adds where each approach
// comes from: a robot's day is start -> m1 -> m2 -> ..., so each of its missions
// is reached from its start or from the end of another mission it does, each
// used once (cycles allowed: the assignment relaxation of routing); and a robot
// that drains more than its battery allows before the low threshold charges for
// at least the energy beyond it. Both optima are lower bounds on the makespan of
// any run that does every mission.

#include <limits>
#include <string>
#include <vector>

namespace hemuro::planning {

constexpr double kNoSchedule = std::numeric_limits<double>::infinity();

// One robot's approaches and battery in the routed form.
struct RobotRouting {
  std::vector<double> work;                 // [mission] [s] the mission's own legs and tasks, from its first goal
  std::vector<double> from_start;           // [mission] [s] from the robot's start to the first goal
  std::vector<std::vector<double>> after;   // [from][to] [s] from a mission's end to another's first goal
  std::vector<double> work_drain;           // [mission] [%] what the mission's own work drains at least
  double drain_per_approach_s = 0.0;        // [%/s] drained per second of approach
  double drain_allowance = kNoSchedule;     // [%] drained in all before the robot must charge; inf: it never must
  double charge_rate = 0.0;                 // [%/s] the fastest it charges
  // A rule that a robot starts a mission only above a level: what it may drain before its last
  // mission starts without charging (inf: no such rule), and per mission what the mission and its
  // cheapest approach drain at least. Before the last of its missions a robot has drained at least
  // the sum of sure_drain over its missions less the largest sure_drain of any it can do.
  double before_last_allowance = kNoSchedule;  // [%]
  std::vector<double> sure_drain;           // [mission] [%]
  double station_detour = kNoSchedule;      // [s] the least a visit to a spot adds to any leg it may drive
};

struct ScheduleProblem {
  std::vector<std::string> robots;
  std::vector<std::string> missions;
  // [robot][mission] [s]; negative: the robot cannot do it. In the routed form: the work plus the
  // cheapest approach, what the assignment form and greedy go by.
  std::vector<std::vector<double>> duration;
  std::vector<RobotRouting> routing;          // per robot; empty: the assignment form
  bool can(std::size_t robot, std::size_t mission) const { return duration[robot][mission] >= 0.0; }
  bool routed() const { return !routing.empty(); }
};

// One robot's load for the missions it does: the sum of durations (assignment form), or the work,
// the cheapest approaches and the charging they force (routed form): the energy beyond what the
// robot may drain at its rate, and one station_detour when it must charge at all. pred, when given, receives
// per mission of `missions` where its approach comes from: -1 the start, else a mission index.
double robot_load(const ScheduleProblem& problem, std::size_t robot, const std::vector<std::size_t>& missions,
                  std::vector<int>* pred = nullptr);

// The largest sure_drain of any mission the robot can do (routed form).
double largest_sure_drain(const ScheduleProblem& problem, std::size_t robot);

struct Schedule {
  std::vector<int> robot_of;         // per mission: index into robots, -1: none
  double makespan = kNoSchedule;     // [s]
};

// The makespan of an assignment: the longest robot's load (kNoSchedule if a mission has no
// robot or one that cannot do it).
double makespan(const ScheduleProblem& problem, const std::vector<int>& robot_of);

// Longest missions first, each to the robot that would finish it earliest.
Schedule greedy_schedule(const ScheduleProblem& problem);

// Every assignment (robots ^ missions): for checking the others on small instances only.
Schedule brute_force_schedule(const ScheduleProblem& problem);

// A lower bound without solving: the longest mission's shortest duration, and the total of the
// shortest durations shared by every robot (below the routed optimum too: a duration counts the
// cheapest approach).
double simple_lower_bound(const ScheduleProblem& problem);

struct SolvedSchedule {
  Schedule best;                     // the best assignment found (greedy's at worst)
  double lower_bound = 0.0;          // [s] proven: no assignment is shorter
  bool optimal = false;              // best.makespan == lower_bound, proven
};

class ScheduleSolver {
public:
  virtual ~ScheduleSolver() = default;
  virtual SolvedSchedule solve(const ScheduleProblem& problem, double time_limit_s) const = 0;
};

} // namespace hemuro::planning
