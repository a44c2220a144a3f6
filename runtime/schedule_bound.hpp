#pragma once
// A scenario's missions as an offline schedule problem in its routed form
// (planning/schedule_problem.hpp), for the exact baseline and the gap of
// `hemuro compare`. Each robot's work on each mission and its approaches from its
// start and from the end of every other mission it can do come from planned path
// lengths in the run's world, at the fastest the robot may drive (its speed limit
// times the scenario's top speed noise) and with timed tasks at their shortest
// noise. A ground robot that drains more than its start level must have charged
// the energy beyond it, at its own rate at best. Auctions, waiting, the detours to the
// stations and the charging rules' margins are left out, so the problem's optimum is a
// lower bound on the makespan of every run without faults that completes every mission.

#include "planning/schedule_problem.hpp"
#include "runtime/prepared_run.hpp"

namespace hemuro::runtime {

planning::ScheduleProblem schedule_problem(const PreparedRun& run);

} // namespace hemuro::runtime
