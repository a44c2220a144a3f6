#pragma once
// A scenario's missions as an offline schedule problem (planning/schedule_problem.hpp),
// for the exact baseline and the gap of `hemuro compare`: each robot's duration for
// each mission on planned path lengths (the run's world) at the robot's driving
// speed (not the bids' estimate speed), from the nearest place any robot could come
// from (its start, a station, another mission's end). Charging, auctions and waiting
// are left out, so the problem's optimum is a lower bound on every run's makespan.

#include "planning/schedule_problem.hpp"
#include "runtime/prepared_run.hpp"

namespace hemuro::runtime {

planning::ScheduleProblem schedule_problem(const PreparedRun& run);

} // namespace hemuro::runtime
