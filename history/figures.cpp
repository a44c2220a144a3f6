#include "history/figures.hpp"

namespace hemuro::history {

std::map<std::string, double> energy_used(const History& history) {
  std::map<std::string, double> used, last;
  for (const Event& e : history) {
    if (e.robot.empty() || e.battery < 0) continue;
    used.try_emplace(e.robot, 0.0);
    if (auto it = last.find(e.robot); it != last.end() && e.battery < it->second) used[e.robot] += it->second - e.battery;
    last[e.robot] = e.battery;
  }
  return used;
}

} // namespace hemuro::history
