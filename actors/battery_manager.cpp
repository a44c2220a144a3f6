#include "actors/robot_modules.hpp"

#include "planning/charging.hpp"
#include "planning/estimate.hpp"

#include <caf/atom.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>

namespace hemuro::actors {

namespace {

using check_atom = caf::atom_constant<caf::atom("check")>;
using offers_atom = caf::atom_constant<caf::atom("offers")>;
using granted_atom = caf::atom_constant<caf::atom("granted")>;
using lapse_atom = caf::atom_constant<caf::atom("lapse")>;

using BatteryIface = proto::BatteryModule::extend<caf::reacts_to<check_atom>, caf::reacts_to<offers_atom, std::string>,
                                                  caf::reacts_to<granted_atom, std::string, std::uint32_t>,
                                                  caf::reacts_to<lapse_atom, std::string, std::uint32_t>>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class BatteryManager : public ActorBase<BatteryIface> {
public:
  BatteryManager(caf::actor_config& cfg, Environment env, BatteryConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::battery, config.robot.name), config_(std::move(config)),
      level_(config_.initial_level), drain_(config_.robot.model->battery) {
    if (drain_.drive_drain_per_m < 0) drain_.drive_drain_per_m = planning::drive_cost_per_m(*config_.robot.model);
  }

  behavior_type make_behavior() override {
    // Robots check out of step with each other: the first check comes after a seeded fraction of the period.
    delayed_send(this, after(uniform(0.0, config_.check_period)), check_atom::value);
    return {
      [this](const proto::MotionUpdate& u) { on_motion(u); },
      [](const proto::InjectFault& f) { crash(f); },
      [this](const proto::ConsumeEnergy& c) { change(-c.amount); },
      [this](const proto::MissionEnergy& m) { remaining_ = m.remaining; },
      [this](const proto::Docked& d) {
        if (phase_ != Phase::reserved || d.request != request_) return;
        phase_ = Phase::docked;
        // Bounded: twice the time to fill up at the rate this spot supplies, plus a minute.
        const double model_rate = config_.robot.model->battery.charge_rate;
        const double rate = reservation_.rate > 0 ? std::min(reservation_.rate, model_rate) : model_rate;
        lapse_after(2.0 * (100.0 - level_) / rate + 60.0);
        event(proto::ChargingEventKind::arrived);
        send(reservation_.spot, proto::ChargeArrived{request_, agent(), config_.client, level_,
                                                     config_.robot.model->battery.charge_rate});
      },
      [this](const proto::CancelCharge& c) {
        if ((phase_ != Phase::reserved && phase_ != Phase::docked) || c.request != request_) return;
        send(reservation_.spot, proto::ChargeAbort{request_, agent(), c.reason});
        event(proto::ChargingEventKind::aborted, c.reason);
        to_idle();
      },
      [this](check_atom) {
        delayed_send(this, after(config_.check_period), check_atom::value);
        check();
      },
      [this](const proto::ChargeBid& b) {
        if (phase_ != Phase::bidding || b.request != request_) return;
        offers_.push_back(planning::SpotOffer{b.station_name, b.spot_name, b.spot_position, b.cost, arrivals_++});
        stations_by_name_[b.station_name] = b.station;
        say("I received a bid from " + b.station_name + " (" + b.spot_name + ", cost " + fmt(b.cost) + ")");
      },
      [this](offers_atom, const std::string& request) {
        if (phase_ != Phase::bidding || request != request_) return;
        std::stable_sort(offers_.begin(), offers_.end(), [](const auto& a, const auto& b) {
          return a.cost != b.cost ? a.cost < b.cost : a.arrival < b.arrival;
        });
        phase_ = Phase::awarding;
        offer_ = 0;
        award_next();
      },
      [this](const proto::ChargeRefusal& r) {
        if (r.request != request_) return;
        if (phase_ == Phase::awarding && offer_ < offers_.size() && offers_[offer_].station == r.station_name) {
          say(r.station_name + " declined: " + r.reason);
          ++offer_;
          award_next();
        }
      },
      [this](granted_atom, const std::string& request, std::uint32_t offer) {
        if (phase_ != Phase::awarding || request != request_ || offer != offer_) return;
        say("No answer from " + offers_[offer_].station + " within the award window");
        ++offer_;
        award_next();
      },
      [this](const proto::ChargeAccept& a) {
        if (phase_ != Phase::awarding || a.request != request_) return;
        phase_ = Phase::reserved;
        reservation_ = a;
        lapse_after(a.reserved_until - now());
        event(proto::ChargingEventKind::granted, a.spot_name);
        say("Charging spot " + a.spot_name + " reserved; heading there");
        send(config_.host, proto::ChargeNeeded{a, level_, reason_});
        report();
      },
      [this](lapse_atom, const std::string& request, std::uint32_t phase_id) {
        if (request != request_ || phase_id != phase_id_) return;
        if (phase_ == Phase::reserved) {
          say("Never reached spot " + reservation_.spot_name + " in time; the reservation lapsed");
          event(proto::ChargingEventKind::aborted, "reservation lapsed");
        } else if (phase_ == Phase::docked) {
          say("No end of charging from " + reservation_.spot_name + "; giving up the spot");
          send(reservation_.spot, proto::ChargeAbort{request_, agent(), "charging took too long"});
          event(proto::ChargingEventKind::aborted, "charging took too long");
        } else {
          return;
        }
        to_idle();
        send(config_.host, proto::ChargeFinished{request, false, level_});
      },
      [this](const proto::ChargeDelivered& d) {
        if (d.request == request_) change(d.amount);
      },
      [this](const proto::ChargeComplete& c) {
        if (c.request != request_ || (phase_ != Phase::docked && phase_ != Phase::reserved)) return;
        event(c.full ? proto::ChargingEventKind::completed : proto::ChargingEventKind::aborted, c.reason);
        say(c.full ? "Charging complete at " + fmt(level_) + " %" : "Charging ended early: " + c.reason);
        const std::string request = request_;
        to_idle();
        send(config_.host, proto::ChargeFinished{request, c.full, level_});
      },
    };
  }

private:
  enum class Phase { idle, checking, bidding, awarding, reserved, docked };

  void event(proto::ChargingEventKind kind, std::string detail = {}) {
    send(services().logger, proto::ChargingEvent{agent(), kind, request_, reservation_.spot_name, level_, std::move(detail)});
  }

  void report() { send(config_.host, proto::BatteryLevel{level_, phase_ != Phase::idle && phase_ != Phase::checking}); }

  void change(double delta) {
    const double before = level_;
    level_ = std::clamp(level_ + delta, 0.0, 100.0);
    report();
    // Crossing the low threshold is checked at once, not only at the next periodic check.
    if (before > config_.rule.low_threshold && level_ <= config_.rule.low_threshold) check();
  }

  void on_motion(const proto::MotionUpdate& u) {
    position_ = u.position;
    if (!baseline_) {
      baseline_ = true;
    } else {
      const double drain = std::max(0.0, u.driving_distance - driving_distance_) * drain_.drive_drain_per_m +
                           std::max(0.0, u.driving_time - driving_time_) * drain_.drive_drain_per_s +
                           std::max(0.0, u.airborne_time - airborne_time_) * drain_.airborne_drain;
      if (drain > 0) change(-drain);
    }
    driving_distance_ = u.driving_distance;
    airborne_time_ = u.airborne_time;
    driving_time_ = u.driving_time;
  }

  // A reserved or docked phase that nothing ends lapses after `seconds`.
  void lapse_after(double seconds) {
    delayed_send(this, after(seconds), lapse_atom::value, request_, ++phase_id_);
  }

  void to_idle() {
    phase_ = Phase::idle;
    offers_.clear();
    reservation_ = {};
    report();
  }

  void check() {
    if (phase_ != Phase::idle) return;
    phase_ = Phase::checking;
    request(services().directory, after(1.0), proto::FindStations{})
      .then(
        [this](const std::vector<proto::StationEntry>& stations) { evaluate(stations); },
        [this](const caf::error&) { phase_ = Phase::idle; });
  }

  void evaluate(const std::vector<proto::StationEntry>& stations) {
    const planning::RobotModel& model = *config_.robot.model;
    std::vector<planning::Plan> plans;
    std::vector<std::size_t> first_leg;
    proto::PlanLegs query{agent(), {}};
    const planning::StartState start{position_, false, false, level_};
    for (const auto& st : stations) {
      auto d = planning::decompose(model, {"lowBattery", {{st.name, st.position}}}, config_.robot.base, false);
      if (!std::holds_alternative<planning::Plan>(d)) continue;
      plans.push_back(std::get<planning::Plan>(std::move(d)));
      first_leg.push_back(query.legs.size());
      for (const auto& leg : planning::motion_legs(plans.back(), start)) query.legs.push_back({leg.from, leg.to, leg.airborne});
    }
    if (plans.empty()) return decide(0.0);
    request(services().world, after(2.0), std::move(query))
      .then(
        [this, plans, first_leg, start](const proto::LegPlans& lp) {
          double reach = std::numeric_limits<double>::infinity();
          for (std::size_t p = 0; p < plans.size(); ++p) {
            const auto legs = planning::motion_legs(plans[p], start);
            std::vector<planning::LegLength> lengths;
            for (std::size_t k = 0; k < legs.size(); ++k) {
              const auto& l = lp.legs.at(first_leg[p] + k);
              lengths.push_back({l.reachable, l.length, l.reason});
            }
            const auto est = planning::estimate(*config_.robot.model, plans[p], start, lengths);
            if (!est.feasible) continue;
            std::size_t charge = 0;
            while (charge < plans[p].steps.size() && plans[p].steps[charge].spec.action != planning::ActionKind::charge)
              ++charge;
            reach = std::min(reach, est.energy_between(0, charge));
          }
          decide(std::isfinite(reach) ? reach : 0.0);
        },
        [this](const caf::error&) { decide(0.0); });
  }

  void decide(double reach) {
    const auto verdict = planning::check_battery(level_, reach, remaining_, config_.rule);
    if (verdict == planning::BatteryVerdict::ok) {
      phase_ = Phase::idle;
      return;
    }
    reason_ = std::string{planning::to_string(verdict)};
    say("Battery " + fmt(level_) + " % (" + reason_ + ": reach " + fmt(reach) + " %, mission " + fmt(remaining_) +
        " %); requesting a charging spot");
    request_ = agent() + "#" + std::to_string(++requests_);
    phase_ = Phase::bidding;
    offers_.clear();
    event(proto::ChargingEventKind::requested, reason_);
    report();
    request(services().directory, after(1.0), proto::FindStations{})
      .then(
        [this, request = request_](const std::vector<proto::StationEntry>& stations) {
          if (phase_ != Phase::bidding || request != request_) return;
          const auto& model = *config_.robot.model;
          for (const auto& st : stations)
            send(st.station, proto::ChargeRequest{request_, agent(), config_.client, model.category, model.name, position_});
          delayed_send(this, after(config_.bid_window), offers_atom::value, request_);
        },
        [this](const caf::error&) { to_idle(); });
  }

  void award_next() {
    if (offer_ >= offers_.size()) {
      say("No charging spot available; asking again at the next check");
      event(proto::ChargingEventKind::no_offer);
      to_idle();
      return;
    }
    const auto& o = offers_[offer_];
    const double speed = travel_speed();
    const double eta = speed > 0 ? planning::distance_2d(position_, o.position) * 1.5 / speed : 60.0;
    send(stations_by_name_.at(o.station), proto::ChargeAward{request_, agent(), config_.client, o.spot, eta});
    delayed_send(this, after(config_.award_window), granted_atom::value, request_, static_cast<std::uint32_t>(offer_));
  }

  double travel_speed() const {
    for (const auto& [name, spec] : config_.robot.model->atomic_tasks)
      if (planning::is_travel(spec.action)) return spec.estimate_speed;
    return 0.0;
  }

  BatteryConfig config_;
  double level_;
  planning::BatterySpec drain_;  // what the battery really spends
  bool baseline_ = false;
  double driving_distance_ = 0.0;
  double airborne_time_ = 0.0;
  double driving_time_ = 0.0;
  proto::Position position_;
  double remaining_ = 0.0;
  Phase phase_ = Phase::idle;
  std::string reason_;
  std::string request_;
  std::uint64_t requests_ = 0;
  std::vector<planning::SpotOffer> offers_;
  std::map<std::string, proto::ChargingStation> stations_by_name_;
  std::size_t offer_ = 0;
  std::uint32_t phase_id_ = 0;  // tells a lapse timer of the current phase from an old one
  std::uint64_t arrivals_ = 0;
  proto::ChargeAccept reservation_;
};

} // namespace

proto::BatteryModule spawn_battery_manager(caf::actor_system& sys, Environment env, BatteryConfig config) {
  return spawn_counted<BatteryManager>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
