#include "runtime/schedule_bound.hpp"

#include "planning/bid_rules.hpp"
#include "planning/estimate.hpp"
#include "runtime/fleet_setup.hpp"

#include <algorithm>
#include <limits>

namespace hemuro::runtime {
namespace {

// The model as it really drives: travel estimated at its controller's limit.
planning::RobotModel at_driving_speed(planning::RobotModel model) {
  for (auto& [name, spec] : model.atomic_tasks)
    if (spec.estimate_speed > 0) spec.estimate_speed = std::max(spec.estimate_speed, model.motion.max_speed);
  return model;
}

planning::TaskRequest request_of(const config::MissionSpec& m) {
  planning::TaskRequest r{m.task, {}};
  for (const auto& g : m.goals) r.goals.push_back({g.name, g.value});
  return r;
}

} // namespace

planning::ScheduleProblem schedule_problem(const PreparedRun& run) {
  const auto& s = run.scenario;
  planning::ScheduleProblem p;
  for (const auto& r : s.robots) p.robots.push_back(r.name);
  for (const auto& m : s.missions) p.missions.push_back(m.id);
  p.duration.assign(s.robots.size(), std::vector<double>(s.missions.size(), -1.0));
  auto world = make_physics_world(run);
  // Where a robot may come from to a mission: a station, or another mission's end (by mission, -1: a station).
  std::vector<std::pair<planning::Position, std::ptrdiff_t>> sources;
  for (const auto& st : s.stations) sources.push_back({st.position.value, -1});
  for (std::size_t m = 0; m < s.missions.size(); ++m)
    if (!s.missions[m].goals.empty())
      sources.push_back({s.missions[m].goals.back().value, static_cast<std::ptrdiff_t>(m)});
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const auto& robot = s.robots[r];
    const auto model = at_driving_speed(*run.models.at(robot.model));
    const bool flies = model.category == planning::Category::uav;
    auto length = [&](const planning::Position& a, const planning::Position& b) {
      const auto e = world->estimate_path(r, {a.x, a.y, a.z}, {b.x, b.y, b.z}, flies);
      return e.reachable ? e.length : std::numeric_limits<double>::infinity();
    };
    const double speed = std::max(1e-6, model.motion.max_speed);
    for (std::size_t m = 0; m < s.missions.size(); ++m) {
      const auto& mission = s.missions[m];
      if (!model.can_do(mission.task) || mission.goals.empty()) continue;
      if (planning::filter_refusal(model, {mission.categories, mission.models})) continue;
      const planning::Position first = mission.goals.front().value;
      auto plan = planning::decompose(model, request_of(mission), robot.base ? robot.base->value : robot.start.value,
                                      false);
      if (!std::holds_alternative<planning::Plan>(plan)) continue;
      const auto& steps = std::get<planning::Plan>(plan);
      const planning::StartState start{first, false, false, 100.0};
      std::vector<planning::LegLength> lengths;
      for (const auto& leg : planning::motion_legs(steps, start))
        lengths.push_back({true, length(leg.from, leg.to), {}});
      const auto est = planning::estimate(model, steps, start, lengths);
      if (!est.feasible) continue;
      double approach = length(robot.start.value, first);
      for (const auto& [from, of] : sources)
        if (of != static_cast<std::ptrdiff_t>(m)) approach = std::min(approach, length(from, first));
      p.duration[r][m] = est.duration + approach / speed;
    }
  }
  return p;
}

} // namespace hemuro::runtime
