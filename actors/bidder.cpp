#include "actors/robot_modules.hpp"

#include "planning/estimate.hpp"

#include <caf/typed_response_promise.hpp>

namespace hemuro::actors {

namespace {

class Bidder : public ActorBase<proto::BidderModule> {
public:
  Bidder(caf::actor_config& cfg, Environment env, BidderConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::bidder, config.robot.name), config_(std::move(config)) {}

  behavior_type make_behavior() override {
    return {
      [this](const proto::EstimateOffer& q) -> caf::result<proto::BidEstimate> { return estimate(q); },
      [](const proto::InjectFault& f) { crash(f); },
    };
  }

private:
  proto::BidEstimate refuse(const std::string& mission, std::string why,
                            planning::RefusalKind kind = planning::RefusalKind::other) {
    return proto::BidEstimate{mission, false, std::move(why), 0, 0, 0, {}, 0, kind};
  }

  caf::result<proto::BidEstimate> estimate(const proto::EstimateOffer& q) {
    const planning::RobotModel& model = *config_.robot.model;
    const auto& offer = q.offer;
    if (auto why = planning::filter_refusal(model, {offer.categories, offer.models}))
      return refuse(offer.mission, *why, planning::RefusalKind::incapable);
    auto decomposed = planning::decompose(model, {offer.task, offer.goals}, config_.robot.base, q.robot.airborne);
    if (auto* err = std::get_if<planning::DecompositionError>(&decomposed)) return refuse(offer.mission, err->reason);
    auto plan = std::make_shared<planning::Plan>(std::get<planning::Plan>(std::move(decomposed)));
    planning::StartState start{q.robot.position, q.robot.airborne, false, q.robot.battery};
    const auto legs = planning::motion_legs(*plan, start);
    const proto::Position end = legs.empty() ? start.position : legs.back().to;
    auto decide = [this, plan, start, offer, end](const std::vector<planning::LegLength>& lengths) {
      const auto est = planning::estimate(*config_.robot.model, *plan, start, lengths);
      const auto d = planning::decide_bid(est, start.battery, offer.deadline, config_.params);
      if (!d.propose) {
        auto r = refuse(offer.mission, d.refusal, d.kind);
        r.short_of_battery = d.short_of_battery;
        return r;
      }
      return proto::BidEstimate{offer.mission, true, {}, d.price, est.energy, est.duration, end, 0, {}};
    };
    if (legs.empty()) return decide({});
    proto::PlanLegs query{agent(), {}};
    for (const auto& leg : legs) query.legs.push_back({leg.from, leg.to, leg.airborne});
    auto rp = make_response_promise<proto::BidEstimate>();
    request(services().world, after(config_.world_timeout), std::move(query))
      .then(
        [rp, decide](const proto::LegPlans& plans) mutable {
          std::vector<planning::LegLength> lengths;
          for (const auto& p : plans.legs) lengths.push_back({p.reachable, p.length, p.reason});
          rp.deliver(decide(lengths));
        },
        [this, rp, mission = offer.mission](const caf::error& err) mutable {
          rp.deliver(refuse(mission, "no path estimate from the world: " + to_string(err)));
        });
    return rp;
  }

  void release_handles() override {
    config_ = {};
  }

  BidderConfig config_;
};

} // namespace

proto::BidderModule spawn_bidder(caf::actor_system& sys, Environment env, BidderConfig config) {
  return spawn_counted<Bidder>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
