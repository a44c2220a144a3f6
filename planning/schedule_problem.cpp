#include "planning/schedule_problem.hpp"

#include <algorithm>
#include <numeric>

namespace hemuro::planning {

double makespan(const ScheduleProblem& p, const std::vector<int>& robot_of) {
  std::vector<double> load(p.robots.size(), 0.0);
  for (std::size_t m = 0; m < p.missions.size(); ++m) {
    const int r = m < robot_of.size() ? robot_of[m] : -1;
    if (r < 0 || static_cast<std::size_t>(r) >= p.robots.size() || !p.can(static_cast<std::size_t>(r), m))
      return kNoSchedule;
    load[static_cast<std::size_t>(r)] += p.duration[static_cast<std::size_t>(r)][m];
  }
  return load.empty() ? 0.0 : *std::max_element(load.begin(), load.end());
}

namespace {
double shortest(const ScheduleProblem& p, std::size_t m) {
  double best = kNoSchedule;
  for (std::size_t r = 0; r < p.robots.size(); ++r)
    if (p.can(r, m)) best = std::min(best, p.duration[r][m]);
  return best;
}
} // namespace

Schedule greedy_schedule(const ScheduleProblem& p) {
  std::vector<std::size_t> order(p.missions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return shortest(p, a) > shortest(p, b); });
  Schedule s;
  s.robot_of.assign(p.missions.size(), -1);
  std::vector<double> load(p.robots.size(), 0.0);
  for (std::size_t m : order) {
    int best = -1;
    for (std::size_t r = 0; r < p.robots.size(); ++r)
      if (p.can(r, m) && (best < 0 || load[r] + p.duration[r][m] <
                                          load[static_cast<std::size_t>(best)] + p.duration[static_cast<std::size_t>(best)][m]))
        best = static_cast<int>(r);
    s.robot_of[m] = best;
    if (best >= 0) load[static_cast<std::size_t>(best)] += p.duration[static_cast<std::size_t>(best)][m];
  }
  s.makespan = makespan(p, s.robot_of);
  return s;
}

Schedule brute_force_schedule(const ScheduleProblem& p) {
  Schedule best;
  const std::size_t robots = p.robots.size(), missions = p.missions.size();
  if (robots == 0) return best;
  std::vector<int> pick(missions, 0);
  while (true) {
    const double span = makespan(p, pick);
    if (span < best.makespan) best = {pick, span};
    std::size_t i = 0;
    while (i < missions && ++pick[i] == static_cast<int>(robots)) pick[i++] = 0;
    if (i == missions) break;
  }
  if (missions == 0) best = {{}, 0.0};
  return best;
}

double simple_lower_bound(const ScheduleProblem& p) {
  if (p.robots.empty()) return p.missions.empty() ? 0.0 : kNoSchedule;
  double longest = 0.0, total = 0.0;
  for (std::size_t m = 0; m < p.missions.size(); ++m) {
    const double d = shortest(p, m);
    longest = std::max(longest, d);
    total += d;
  }
  return std::max(longest, total / static_cast<double>(p.robots.size()));
}

} // namespace hemuro::planning
