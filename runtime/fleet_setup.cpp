#include "runtime/fleet_setup.hpp"

#include "physics/route_oracle.hpp"
#include "physics/world.hpp"
#include "planning/charging.hpp"
#include "planning/estimate.hpp"
#include "planning/path_oracle.hpp"

#include <map>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

planning::MissionOffer offer_of(const config::MissionSpec& m) {
  planning::MissionOffer o;
  o.mission = m.id;
  o.task = m.task;
  for (const auto& g : m.goals) o.goals.push_back({g.name, g.value});
  o.deadline = m.deadline;
  o.categories = m.categories;
  o.models = m.models;
  return o;
}

planning::MissionSpec spec_of(const config::MissionSpec& m, double expires_after) {
  double expires = m.expires_at;
  if (expires <= 0 && expires_after > 0) expires = m.offer_at + expires_after;
  return planning::MissionSpec{offer_of(m), m.offer_at, m.assign, m.emergency, expires};
}

// A robot body's route oracle as the planning core asks it.
class BodyPathOracle final : public planning::PathOracle {
public:
  explicit BodyPathOracle(std::shared_ptr<const physics::RouteOracle> routes) : routes_(std::move(routes)) {}
  std::optional<planning::LegLength> length(const planning::Leg& leg) const override {
    const auto e = routes_->estimate({leg.from.x, leg.from.y, leg.from.z}, {leg.to.x, leg.to.y, leg.to.z}, leg.airborne);
    if (!e) return std::nullopt;
    return planning::LegLength{e->reachable, e->length, e->reason};
  }

private:
  std::shared_ptr<const physics::RouteOracle> routes_;
};

actors::Intensity intensity(const config::SupervisionParams::Intensity& i) { return {i.restarts, i.period}; }

// Where a UAV may come down safely: its base, then every spot that charges it.
std::vector<planning::Goal> landing_places(const config::Scenario& s, const planning::RobotModel& model,
                                           const planning::Position& base) {
  std::vector<planning::Goal> out{{"base", base}};
  for (const auto& st : s.stations)
    for (const auto& spot : st.spots)
      if (planning::spot_accepts(spot.spec, model.category, model.name)) out.push_back({spot.spec.name, spot.spec.position});
  return out;
}

} // namespace

actors::ScenarioTree make_scenario_tree(const PreparedRun& run, double expires_after) {
  const config::Scenario& s = run.scenario;
  actors::ScenarioTree fleet;
  for (const auto& st : s.stations) {
    actors::StationConfig c;
    c.name = st.name;
    c.position = st.position.value;
    c.fixed_cost = st.fixed_cost;
    for (const auto& spot : st.spots) c.spots.push_back(spot.spec);
    c.arrival_margin = s.battery.arrival_margin;
    c.charge_tick = s.battery.charge_tick;
    fleet.stations.push_back(std::move(c));
  }
  std::map<std::string, std::shared_ptr<const planning::PathOracle>> oracles;  // by model: one body each
  const auto backend = run.backend == "bullet" ? physics::Backend::bullet : physics::Backend::kinematic;
  for (const auto& [name, body] : run.bodies)
    oracles[name] = std::make_shared<BodyPathOracle>(physics::make_route_oracle(run.compiled, body, backend));
  // Calibrated estimates: each robot reasons on a copy of its model; the world keeps the original.
  std::map<std::string, std::shared_ptr<const planning::RobotModel>> estimate_models;
  for (const auto& [name, model] : run.models)
    estimate_models[name] = s.auction.calibrated_estimates
                              ? std::make_shared<const planning::RobotModel>(planning::calibrated_estimates(*model))
                              : model;
  for (const auto& r : s.robots) {
    const auto& model = estimate_models.at(r.model);
    actors::RobotAgentConfig c;
    c.robot = actors::RobotIdentity{r.name, model, r.base ? r.base->value : r.start.value, oracles.at(r.model)};
    c.initial.name = r.name;
    c.initial.model = model->name;
    c.initial.category = model->category;
    c.initial.position = r.start.value;
    c.initial.yaw = r.yaw;
    c.initial.battery = r.battery;
    // A UAV that would end a mission at or below the low threshold would have to come down in the middle of
    // the next one: it declines such work and charges first, whatever the estimates.
    const bool uav = model->category == planning::Category::uav;
    c.bid = planning::BidParams{s.auction.alpha, s.auction.battery_reserve, s.battery.low_threshold,
                                s.auction.calibrated_estimates || uav};
    if (uav) c.landing_places = landing_places(s, *model, c.robot.base);
    c.bid_latency_min = s.auction.bid_latency_min;
    c.bid_latency_max = s.auction.bid_latency_max;
    c.bid_window = s.auction.bid_window;
    c.queue = s.auction.queue;
    c.award_window = s.auction.award_window;
    c.battery_rule = planning::BatteryRule{s.battery.low_threshold};
    c.battery_check_period = s.battery.check_period;
    c.charge_bid_window = s.battery.charge_bid_window;
    c.charge_close_when_answered = s.auction.close_when_answered;
    c.shortage_wait = s.auction.close_when_answered ? std::min(s.auction.bid_window, s.auction.reoffer_interval)
                                                    : s.auction.bid_window;
    c.charge_award_window = s.battery.charge_award_window;
    c.status_period = s.status_period;
    c.speed_noise = s.noise.speed;
    c.duration_noise = s.noise.duration;
    fleet.robots.push_back(std::move(c));
  }
  std::shared_ptr<const planning::Allocator> allocator =
    planning::make_allocator(s.auction.allocator, planning::AllocatorOptions{s.auction.aging, s.auction.scarcity});
  std::map<std::string, actors::OwnerConfig> owners;
  for (const auto& m : s.missions) {
    auto& o = owners[m.owner];
    o.name = m.owner;
    o.allocator = allocator;
    o.auction = planning::BookSettings{.bid_window = s.auction.bid_window,
                                       .award_window = s.auction.award_window,
                                       .reoffer_interval = s.auction.reoffer_interval,
                                       .max_reallocations = s.auction.max_reallocations,
                                       .watchdog_grace = s.auction.watchdog_grace,
                                       .offer_to = s.auction.offer_to,
                                       .close_when_answered = s.auction.close_when_answered,
                                       .unallocated_wait = s.auction.unallocated_wait};
    o.missions.push_back(spec_of(m, s.auction.expires_after > 0 ? s.auction.expires_after : expires_after));
  }
  for (auto& [name, o] : owners) fleet.owners.push_back(std::move(o));
  const auto& sv = s.supervision;
  fleet.supervision = {intensity(sv.scenario), intensity(sv.services), intensity(sv.stations),
                       intensity(sv.fleet),    intensity(sv.owners),   sv.restart_delay};
  return fleet;
}

std::vector<actors::RobotBattery> robot_batteries(const PreparedRun& run) {
  std::vector<actors::RobotBattery> out;
  for (const auto& r : run.scenario.robots) out.push_back({run.models.at(r.model), r.battery});
  return out;
}

std::shared_ptr<physics::World> make_physics_world(const PreparedRun& run) {
  if (run.backend == "ros")
    throw std::invalid_argument(run.scenario.file + ": the ros backend's world is made by ros/ros_run.hpp (hemuro run)");
  std::shared_ptr<physics::World> world =
    run.backend == "bullet" ? physics::make_bullet_world(run.compiled) : physics::make_kinematic_world(run.compiled);
  add_robots(run, *world);
  return world;
}

void add_robots(const PreparedRun& run, physics::World& world) {
  for (const auto& r : run.scenario.robots) {
    physics::Pose start;
    start.position = {r.start.value.x, r.start.value.y, r.start.value.z};
    start.yaw = r.yaw;
    world.add_robot(r.name, run.bodies.at(r.model), start);
  }
}

} // namespace hemuro::runtime
