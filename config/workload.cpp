#include "config/workload.hpp"

#include "config/yaml_entry.hpp"

#include <algorithm>

namespace hemuro::config {

namespace {

std::string seconds(double s) { return show_number(s) + " s"; }

} // namespace

std::vector<TimerLoad> timer_load(const Scenario& s) {
  const double t = s.max_time;
  const double robots = static_cast<double>(s.robots.size());
  const std::string fleet = std::to_string(s.robots.size()) + " robot" + (s.robots.size() == 1 ? "" : "s");
  std::vector<TimerLoad> load = {
    {"physics.rate_hz", "world steps at " + std::to_string(static_cast<int>(s.control_rate)) + " Hz", t * s.control_rate},
    {"status.period", "status reports of " + fleet + " every " + seconds(s.status_period), t * robots / s.status_period},
    {"battery.check_period", "battery checks of " + fleet + " every " + seconds(s.battery.check_period),
     t * robots / s.battery.check_period},
    {"battery.charge_tick", "charge ticks of " + fleet + " every " + seconds(s.battery.charge_tick),
     t * robots / s.battery.charge_tick},
    {"auction.reoffer_interval",
     "offers of " + std::to_string(s.missions.size()) + " missions every " +
       seconds(s.auction.bid_window + s.auction.reoffer_interval),
     t * static_cast<double>(s.missions.size()) / (s.auction.bid_window + s.auction.reoffer_interval)},
  };
  std::stable_sort(load.begin(), load.end(), [](const TimerLoad& a, const TimerLoad& b) { return a.events > b.events; });
  return load;
}

double total_events(const std::vector<TimerLoad>& load) {
  double sum = 0.0;
  for (const auto& l : load) sum += l.events;
  return sum;
}

} // namespace hemuro::config
