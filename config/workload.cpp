#include "config/workload.hpp"

#include "config/yaml_entry.hpp"

#include <algorithm>

namespace hemuro::config {

namespace {

std::string seconds(double s) { return show_number(s) + " s"; }

} // namespace

std::vector<TimerLoad> timer_load(const Scenario& s) {
  const double robots = static_cast<double>(s.robots.size());
  const std::string fleet = std::to_string(s.robots.size()) + " robot" + (s.robots.size() == 1 ? "" : "s");
  const double reoffer = s.auction.bid_window + s.auction.reoffer_interval;
  std::vector<TimerLoad> load = {
    {"physics.rate_hz", "world steps at " + std::to_string(static_cast<int>(s.control_rate)) + " Hz", s.control_rate, 0.0},
    {"status.period", "status reports of " + fleet + " every " + seconds(s.status_period), robots / s.status_period,
     s.status_period},
    {"battery.check_period", "battery checks of " + fleet + " every " + seconds(s.battery.check_period),
     robots / s.battery.check_period, s.battery.check_period},
    {"battery.charge_tick", "charge ticks of " + fleet + " every " + seconds(s.battery.charge_tick),
     robots / s.battery.charge_tick, s.battery.charge_tick},
    {"auction.reoffer_interval",
     "offers of " + std::to_string(s.missions.size()) + " missions every " + seconds(reoffer),
     static_cast<double>(s.missions.size()) / reoffer, reoffer},
  };
  std::stable_sort(load.begin(), load.end(), [](const TimerLoad& a, const TimerLoad& b) { return a.rate > b.rate; });
  return load;
}

double total_rate(const std::vector<TimerLoad>& load) {
  double sum = 0.0;
  for (const auto& l : load) sum += l.rate;
  return sum;
}

} // namespace hemuro::config
