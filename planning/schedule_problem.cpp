#include "planning/schedule_problem.hpp"

#include "planning/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hemuro::planning {

double largest_sure_drain(const ScheduleProblem& p, std::size_t r) {
  double largest = 0.0;
  for (std::size_t m = 0; m < p.missions.size(); ++m)
    if (p.can(r, m)) largest = std::max(largest, p.routing[r].sure_drain[m]);
  return largest;
}

double robot_load(const ScheduleProblem& p, std::size_t r, const std::vector<std::size_t>& missions,
                  std::vector<int>* pred) {
  if (pred) pred->assign(missions.size(), -1);
  if (!p.routed()) {
    double load = 0.0;
    for (std::size_t m : missions) load += p.duration[r][m];
    return load;
  }
  const auto& route = p.routing[r];
  const std::size_t k = missions.size();
  if (k == 0) return 0.0;
  // Rows: the robot's missions; columns: where each approach comes from (the others' ends, then the start).
  constexpr double kNever = 1e12;
  std::vector<double> cost(k * (k + 1), kNever);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      const double a = route.after[missions[j]][missions[i]];
      if (i != j && a >= 0.0 && std::isfinite(a)) cost[i * (k + 1) + j] = a;
    }
    const double s = route.from_start[missions[i]];
    if (s >= 0.0 && std::isfinite(s)) cost[i * (k + 1) + k] = s;
  }
  const auto column = min_cost_assignment(cost, k, k + 1);
  double work = 0.0, approach = 0.0, drain = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double a = cost[i * (k + 1) + column[i]];
    if (a >= kNever) return kNoSchedule;
    work += route.work[missions[i]];
    drain += route.work_drain[missions[i]];
    approach += a;
    if (pred) (*pred)[i] = column[i] == k ? -1 : static_cast<int>(missions[column[i]]);
  }
  drain += approach * route.drain_per_approach_s;
  double beyond = std::isfinite(route.drain_allowance) ? drain - route.drain_allowance : 0.0;
  if (std::isfinite(route.before_last_allowance)) {
    double sure = 0.0;
    for (std::size_t m : missions) sure += route.sure_drain[m];
    beyond = std::max(beyond, sure - largest_sure_drain(p, r) - route.before_last_allowance);
  }
  if (beyond <= 0.0) return work + approach;
  if (route.charge_rate <= 0.0 || !std::isfinite(route.station_detour)) return kNoSchedule;
  return work + approach + beyond / route.charge_rate + route.station_detour;
}

double makespan(const ScheduleProblem& p, const std::vector<int>& robot_of) {
  std::vector<std::vector<std::size_t>> of(p.robots.size());
  for (std::size_t m = 0; m < p.missions.size(); ++m) {
    const int r = m < robot_of.size() ? robot_of[m] : -1;
    if (r < 0 || static_cast<std::size_t>(r) >= p.robots.size() || !p.can(static_cast<std::size_t>(r), m))
      return kNoSchedule;
    of[static_cast<std::size_t>(r)].push_back(m);
  }
  double span = 0.0;
  for (std::size_t r = 0; r < p.robots.size(); ++r) span = std::max(span, robot_load(p, r, of[r]));
  return span;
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
  std::vector<std::vector<std::size_t>> of(p.robots.size());
  for (std::size_t m : order) {
    int best = -1;
    double best_load = kNoSchedule;
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      if (!p.can(r, m)) continue;
      of[r].push_back(m);
      const double load = robot_load(p, r, of[r]);
      of[r].pop_back();
      if (best < 0 || load < best_load) best = static_cast<int>(r), best_load = load;
    }
    s.robot_of[m] = best;
    if (best >= 0) of[static_cast<std::size_t>(best)].push_back(m);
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
