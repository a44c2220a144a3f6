#pragma once
// How much a run may have to do until max_time, counted before it starts: the bound that keeps a
// scenario with tiny periods or a huge max_time from spinning for hours (limits::max_timer_events).

#include "config/scenario.hpp"

#include <string>
#include <vector>

namespace hemuro::config {

// One source of timer events, counted as if it ran from 0 to max_time.
struct TimerLoad {
  std::string entry;   // the parameter that sets its period, e.g. "status.period"
  std::string what;    // e.g. "status reports of 3 robots every 0.5 s"
  double events = 0.0;
};

// World steps, status reports, battery checks, charge ticks and re-offers, largest first.
std::vector<TimerLoad> timer_load(const Scenario& scenario);

double total_events(const std::vector<TimerLoad>& load);

} // namespace hemuro::config
