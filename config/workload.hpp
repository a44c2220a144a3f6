#pragma once
// How much a run's timers make it do per simulated second, counted before it starts: the bound that
// keeps tiny periods from making every simulated second cost minutes (limits::max_event_rate). A long
// run is no problem in itself: a run ends when its missions do, and memory is bounded elsewhere.

#include "config/scenario.hpp"

#include <string>
#include <vector>

namespace hemuro::config {

// One source of timer events, as if it ran all the time.
struct TimerLoad {
  std::string entry;   // the parameter that sets its period, e.g. "status.period"
  std::string what;    // e.g. "status reports of 3 robots every 0.5 s"
  double rate = 0.0;   // [events per simulated second]
  double period = 0.0; // [s] of one source (one robot, one mission); 0 for the world's steps
};

// World steps, status reports, battery checks, charge ticks and re-offers, largest first.
std::vector<TimerLoad> timer_load(const Scenario& scenario);

double total_rate(const std::vector<TimerLoad>& load);

} // namespace hemuro::config
