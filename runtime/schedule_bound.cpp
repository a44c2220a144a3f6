#include "runtime/schedule_bound.hpp"

#include "planning/bid_rules.hpp"
#include "planning/estimate.hpp"
#include "runtime/fleet_setup.hpp"

#include "planning/charging.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

namespace hemuro::runtime {
namespace {

constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// The model at its fastest: travel at its controller's limit times the top speed noise, timed tasks at
// their shortest.
planning::RobotModel at_fastest(planning::RobotModel model, const config::NoiseParams& noise) {
  model.motion.max_speed *= 1.0 + noise.speed;
  for (auto& [name, spec] : model.atomic_tasks) {
    if (spec.estimate_speed > 0) spec.estimate_speed = std::max(spec.estimate_speed, model.motion.max_speed);
    spec.duration *= 1.0 - noise.duration;
  }
  return model;
}

planning::TaskRequest request_of(const config::MissionSpec& m) {
  planning::TaskRequest r{m.task, {}};
  for (const auto& g : m.goals) r.goals.push_back({g.name, g.value});
  return r;
}

struct Work {
  double seconds = -1.0;  // negative: the robot cannot do the mission
  double drain = 0.0;     // [%]
  planning::Position end; // where the robot is when it is done
  std::vector<std::tuple<planning::Position, planning::Position, double>> legs;  // what it drives [s]
};

} // namespace

planning::ScheduleProblem schedule_problem(const PreparedRun& run) {
  const auto& s = run.scenario;
  const std::size_t missions = s.missions.size();
  planning::ScheduleProblem p;
  for (const auto& r : s.robots) p.robots.push_back(r.name);
  for (const auto& m : s.missions) p.missions.push_back(m.id);
  p.duration.assign(s.robots.size(), std::vector<double>(missions, -1.0));
  p.routing.resize(s.robots.size());
  auto world = make_physics_world(run);
  for (std::size_t r = 0; r < s.robots.size(); ++r) {
    const auto& robot = s.robots[r];
    const auto model = at_fastest(*run.models.at(robot.model), s.noise);
    const bool flies = model.category == planning::Category::uav;
    const double speed = std::max(1e-6, model.motion.max_speed);
    auto seconds = [&](const planning::Position& a, const planning::Position& b) {
      const auto e = world->estimate_path(r, {a.x, a.y, a.z}, {b.x, b.y, b.z}, flies);
      return e.reachable ? e.length / speed : kUnreachable;
    };
    const auto& battery = model.battery;
    const double per_m = battery.drive_drain_per_m < 0 ? planning::drive_cost_per_m(model) : battery.drive_drain_per_m;
    auto& route = p.routing[r];
    route.drain_per_approach_s = flies ? 0.0 : battery.drive_drain_per_s + per_m * speed;
    // A battery cannot go below empty: what a ground robot drains beyond its start level it charged first.
    if (!flies && route.drain_per_approach_s > 0.0) {
      route.drain_allowance = std::max(0.0, robot.battery);
      route.charge_rate = battery.charge_rate;
    }
    std::vector<Work> work(missions);
    for (std::size_t m = 0; m < missions; ++m) {
      const auto& mission = s.missions[m];
      if (!model.can_do(mission.task) || mission.goals.empty()) continue;
      if (planning::filter_refusal(model, {mission.categories, mission.models})) continue;
      auto plan = planning::decompose(model, request_of(mission), robot.base ? robot.base->value : robot.start.value,
                                      false);
      if (!std::holds_alternative<planning::Plan>(plan)) continue;
      const auto& steps = std::get<planning::Plan>(plan);
      const planning::StartState start{mission.goals.front().value, false, false, 100.0};
      std::vector<planning::LegLength> lengths;
      double drain = 0.0;
      for (const auto& step : steps.steps) drain += step.spec.cost;
      planning::Position end = start.position;
      Work w;
      for (const auto& leg : planning::motion_legs(steps, start)) {
        const double t = seconds(leg.from, leg.to);
        lengths.push_back({t < kUnreachable, t * speed, {}});
        drain += t * route.drain_per_approach_s;
        end = leg.to;
        w.legs.push_back({leg.from, leg.to, t});
      }
      const auto est = planning::estimate(model, steps, start, lengths);
      if (!est.feasible) continue;
      w.seconds = est.duration, w.drain = drain, w.end = end;
      work[m] = std::move(w);
    }
    route.work.assign(missions, -1.0);
    route.work_drain.assign(missions, 0.0);
    route.from_start.assign(missions, kUnreachable);
    route.after.assign(missions, std::vector<double>(missions, kUnreachable));
    route.sure_drain.assign(missions, 0.0);
    // Every leg the robot may drive: its approaches and its missions' own legs.
    std::vector<std::tuple<planning::Position, planning::Position, double>> legs;
    for (std::size_t m = 0; m < missions; ++m) {
      if (work[m].seconds < 0) continue;
      const auto first = s.missions[m].goals.front().value;
      route.work[m] = work[m].seconds;
      route.work_drain[m] = work[m].drain;
      route.from_start[m] = seconds(robot.start.value, first);
      legs.push_back({robot.start.value, first, route.from_start[m]});
      double cheapest = route.from_start[m];
      for (std::size_t from = 0; from < missions; ++from) {
        if (from == m || work[from].seconds < 0) continue;
        route.after[from][m] = seconds(work[from].end, first);
        cheapest = std::min(cheapest, route.after[from][m]);
        legs.push_back({work[from].end, first, route.after[from][m]});
      }
      if (cheapest < kUnreachable) p.duration[r][m] = work[m].seconds + cheapest;
      route.sure_drain[m] = work[m].drain + (cheapest < kUnreachable ? cheapest * route.drain_per_approach_s : 0.0);
      legs.insert(legs.end(), work[m].legs.begin(), work[m].legs.end());
    }
    // Bids refuse at or below the low threshold, and with one mission held a robot starts what it won
    // at once: it starts its last mission above the threshold.
    if (std::isfinite(route.drain_allowance) && s.auction.queue <= 1)
      route.before_last_allowance = std::max(0.0, robot.battery - s.battery.low_threshold);
    // Charging takes a visit to a spot that takes this robot: u -> spot -> v instead of u -> v.
    if (std::isfinite(route.drain_allowance)) {
      for (const auto& st : s.stations)
        for (const auto& spot : st.spots) {
          if (!planning::spot_accepts(spot.spec, model.category, model.name)) continue;
          std::map<std::pair<double, double>, double> to_spot, from_spot;
          for (const auto& [u, v, direct] : legs) {
            if (!(direct < kUnreachable)) continue;
            auto key = [](const planning::Position& x) { return std::pair{x.x, x.y}; };
            auto [a, fresh_a] = to_spot.try_emplace(key(u), 0.0);
            if (fresh_a) a->second = seconds(u, spot.spec.position);
            auto [b, fresh_b] = from_spot.try_emplace(key(v), 0.0);
            if (fresh_b) b->second = seconds(spot.spec.position, v);
            route.station_detour = std::min(route.station_detour, std::max(0.0, a->second + b->second - direct));
          }
        }
    }
  }
  return p;
}

} // namespace hemuro::runtime
