#pragma once
// A robot's queue of missions (planning ahead: the scenario's `queue`, 1 = the
// thesis's rule): what it holds after the running mission, where and when it
// will be free, and whether one more mission fits. A robot appends what it
// wins at the end of its queue, so its bid for a mission is the cost of
// appending it: priced from where and with what battery its queue ends, and
// `wait` says how long the robot needs before it could begin. Pure.

#include "planning/bid_rules.hpp"
#include "planning/position.hpp"

#include <deque>
#include <string>

namespace hemuro::planning {

struct QueuedMission {
  std::string mission;
  std::uint32_t auction = 0;
  double duration = 0.0;   // [s] estimated, from the end of what comes before it
  double energy = 0.0;     // [battery %] estimated
  Position end;            // [m] where it leaves the robot
  double begin_by = 0.0;   // [s] simulated: the owner's bound on its beginning
};

// What the robot is busy with now: the running mission's expected end.
struct RunningWork {
  bool busy = false;
  double until = 0.0;            // [s] simulated, expected end
  double energy_left = 0.0;      // [battery %] it still needs
  Position end;                  // [m] where it will leave the robot
};

struct ScheduleEnd {
  Position position;             // [m] where the robot will be when it has done what it holds
  double battery = 0.0;          // [%] then, by the estimates
  double wait = 0.0;             // [s] from now until then
};

ScheduleEnd schedule_end(const Position& here, double battery, double now, const RunningWork& running,
                         const std::deque<QueuedMission>& queue);

// Whether to bid for one more mission behind what the robot holds: decide_bid on the estimate from
// the schedule's end, and, when the robot already holds work, only if the battery stays above the
// low threshold once this one is done too (its charging then comes between missions).
BidDecision decide_queued_bid(const Estimate& estimate, const ScheduleEnd& end, double deadline,
                              const BidParams& params, bool holds_work);

} // namespace hemuro::planning
