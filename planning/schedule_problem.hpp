#pragma once
// The allocation with the schedule, offline: which robot does each mission so
// that the last robot finishes first (makespan), given how long each robot
// takes for each mission. A mission's duration on a robot counts its own legs
// and tasks and, for the approach, the shortest way any robot could come to its
// first goal (from a robot's start or from another mission's end), so the
// optimum of this problem is a lower bound on every run's makespan. An exact
// solver (optimize/, a MILP) sits behind ScheduleSolver; greedy and brute force
// are here. Pure.

#include <limits>
#include <string>
#include <vector>

namespace hemuro::planning {

struct ScheduleProblem {
  std::vector<std::string> robots;
  std::vector<std::string> missions;
  std::vector<std::vector<double>> duration;  // [robot][mission] [s]; negative: the robot cannot do it
  bool can(std::size_t robot, std::size_t mission) const { return duration[robot][mission] >= 0.0; }
};

constexpr double kNoSchedule = std::numeric_limits<double>::infinity();

struct Schedule {
  std::vector<int> robot_of;         // per mission: index into robots, -1: none
  double makespan = kNoSchedule;     // [s]
};

// The makespan of an assignment: the longest robot's sum of durations (kNoSchedule if a
// mission has no robot or one that cannot do it).
double makespan(const ScheduleProblem& problem, const std::vector<int>& robot_of);

// Longest missions first, each to the robot that would finish it earliest.
Schedule greedy_schedule(const ScheduleProblem& problem);

// Every assignment (robots ^ missions): for checking the others on small instances only.
Schedule brute_force_schedule(const ScheduleProblem& problem);

// A lower bound without solving: the longest mission's shortest duration, and the total of the
// shortest durations shared by every robot.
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
