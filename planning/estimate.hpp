#pragma once
// Cost (battery %) and duration (s) estimates of a plan, step by step, from a
// start state. Motion steps are priced by the length of the path the robot
// would take; those lengths come from outside (a path oracle: the physics
// planner, or the straight line) so that this stays pure.

#include "planning/decomposition.hpp"

#include <string>
#include <vector>

namespace hemuro::planning {

struct StartState {
  Position position;       // world frame [m]; z is the floor height when landed
  bool airborne = false;
  bool armed = false;
  double battery = 100.0;  // [%]
};

// One motion of a plan, to be measured by the path oracle.
struct Leg {
  std::size_t step = 0;  // index in Plan::steps
  Position from;
  Position to;
  bool airborne = false;
};

struct LegLength {
  bool reachable = true;
  double length = 0.0;  // [m]
  std::string reason;   // when unreachable
};

struct StepEstimate {
  double energy = 0.0;    // [battery %]
  double duration = 0.0;  // [s]
};

struct Estimate {
  bool feasible = true;
  std::string reason;                // why not feasible
  double energy = 0.0;               // [battery %] whole plan
  double duration = 0.0;             // [s] whole plan
  std::vector<StepEstimate> steps;   // per step, same order as the plan

  // Energy of steps [from, to): e.g. what is left to spend from step `from` on.
  double energy_between(std::size_t from, std::size_t to) const;
  double energy_from(std::size_t from) const { return energy_between(from, steps.size()); }
};

// The travel steps of `plan` started in `start`, in order.
std::vector<Leg> motion_legs(const Plan& plan, const StartState& start);

// Straight-line lengths, the oracle of a world without obstacles.
std::vector<LegLength> straight_line_lengths(const std::vector<Leg>& legs);

// The model with estimates calibrated on its own physics: ground travel at the controller's speed
// limit and its energy from the battery's drain (per metre, and per second at that speed) instead
// of the model's estimate_speed and cost_per_m (the thesis's figures, wrong by design).
RobotModel calibrated_estimates(RobotModel model);

// `lengths` holds one entry per leg of motion_legs(plan, start).
Estimate estimate(const RobotModel& model, const Plan& plan, const StartState& start,
                  const std::vector<LegLength>& lengths);

} // namespace hemuro::planning
