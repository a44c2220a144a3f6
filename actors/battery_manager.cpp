#include "actors/robot_modules.hpp"

#include "planning/charging_session.hpp"
#include "planning/estimate.hpp"
#include "planning/station_reach.hpp"

#include <caf/atom.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdio>
#include <limits>

namespace hemuro::actors {

namespace {

using check_atom = caf::atom_constant<caf::atom("check")>;
using charge_timer_atom = caf::atom_constant<caf::atom("chtimer")>;

using BatteryIface = proto::BatteryModule::extend<
  caf::reacts_to<check_atom>, caf::reacts_to<charge_timer_atom, std::uint8_t, std::string, std::uint32_t>>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

using planning::ChargeTimerKind;
using Session = planning::ChargingSession;

class BatteryManager : public ActorBase<BatteryIface> {
public:
  BatteryManager(caf::actor_config& cfg, Environment env, BatteryConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::battery, config.robot.name), config_(std::move(config)),
      level_(config_.initial_level), session_(config_.robot.name, config_.bid_window, config_.award_window, config_.close_when_answered) {}

  behavior_type make_behavior() override {
    // A spot that goes down (its station crashed) ends the session at once.
    set_down_handler([this](const caf::down_msg& d) {
      if (!spot_ || d.source != spot_.address()) return;
      spot_ = nullptr;
      carry_out(session_.on_complete(session_.request(), false, "the charging spot went down"));
    });
    // Robots check out of step with each other: the first check comes after a seeded fraction of the period.
    delayed_send(this, after(uniform(0.0, config_.check_period)), check_atom::value);
    return {
      [this](const proto::MotionUpdate& u) {
        position_ = u.position;
        airborne_ = u.airborne;
        set_level(u.battery);
      },
      [](const proto::InjectFault& f) { crash(f); },
      [this](const proto::MissionEnergy& m) {
        remaining_ = m.remaining;
        if (m.wanted > 0.0) {
          wanted_ = m.wanted;
          check();
        }
      },
      [this](const proto::Docked& d) {
        const double model_rate = config_.robot.model->battery.charge_rate;
        const double limit = session_.reservation().max_rate;
        const double rate = limit > 0 ? std::min(limit, model_rate) : model_rate;
        carry_out(session_.on_docked(d.request, (100.0 - level_) / rate, now()));
      },
      [this](const proto::CancelCharge& c) {
        const bool active = session_.active();
        carry_out(session_.cancel(c.request, c.reason));
        if (active && !session_.active()) report();  // the agent takes work again
      },
      [this](check_atom) {
        delayed_send(this, after(config_.check_period), check_atom::value);
        check();
      },
      [this](const proto::ChargeBid& b) {
        if (b.request != session_.request()) return;
        stations_[b.station_name] = b.station;
        carry_out(session_.on_offer(planning::SpotOffer{b.station_name, b.spot_name, b.spot_position, b.cost, 0}));
        close_if_answered();
      },
      [this](const proto::ChargeRefusal& r) {
        carry_out(session_.on_refusal(r.request, r.station_name, r.reason, position_, travel_speed(), now()));
        close_if_answered();
      },
      [this](const proto::ChargeAccept& a) {
        const bool again = a.request == session_.request() && a.spot_name == session_.reservation().spot &&
                           (session_.phase() == Session::Phase::reserved || session_.phase() == Session::Phase::docked);
        if (again) return;  // the reservation came twice: it is ours already
        const bool wanted = a.request == session_.request() && session_.phase() == Session::Phase::awarding;
        if (!wanted) {
          // A reservation that came too late (the robot moved on): free the spot now, not at its expiry.
          tell(a.spot, proto::ChargeAbort{a.request, agent(), "no longer wanted"});
          return;
        }
        spot_ = a.spot;
        monitor(spot_);
        accepted_ = a;
        carry_out(session_.on_accept({a.request, a.station_name, a.spot_name, a.spot_position, a.rate,
                                      a.reserved_until},
                                     now()));
      },
      [this](const proto::ChargeComplete& c) { carry_out(session_.on_complete(c.request, c.full, c.reason)); },
      [this](charge_timer_atom, std::uint8_t kind, const std::string& request, std::uint32_t token) {
        switch (static_cast<ChargeTimerKind>(kind)) {
          case ChargeTimerKind::close_bids:
            return carry_out(session_.close_bids(request, position_, travel_speed(), now()));
          case ChargeTimerKind::award_window:
            return carry_out(session_.award_window_passed(request, token, position_, travel_speed(), now()));
          case ChargeTimerKind::lapse: return carry_out(session_.lapse(request, token));
          case ChargeTimerKind::arrival_retry: return carry_out(session_.arrival_retry(request, token, now()));
        }
      },
    };
  }

private:
  void close_if_answered() {
    if (session_.answered_by_all()) carry_out(session_.close_bids(session_.request(), position_, travel_speed(), now()));
  }

  void report() {
    reported_active_ = session_.active();
    send(config_.host, proto::BatteryLevel{level_, reported_active_});
  }

  void set_level(double level) {
    const double before = level_;
    level_ = level;
    if (level_ > before) session_.on_charging(session_.request());
    if (level_ != before) report();
    // Crossing the low threshold is checked at once, not only at the next periodic check.
    if (before > config_.rule.low_threshold && level_ <= config_.rule.low_threshold) check();
  }

  void carry_out(const planning::charge::Actions& actions) {
    namespace charge = planning::charge;
    for (const auto& action : actions) {
      if (auto* t = std::get_if<charge::Timer>(&action)) {
        delayed_send(this, after(t->at - now()), charge_timer_atom::value, static_cast<std::uint8_t>(t->kind),
                     t->request, t->token);
      } else if (auto* r = std::get_if<charge::SendRequests>(&action)) {
        request_spots(r->request);
      } else if (auto* a = std::get_if<charge::SendAward>(&action)) {
        auto it = stations_.find(a->station);
        if (it != stations_.end())
          tell(it->second, proto::ChargeAward{a->request, agent(), config_.client, a->spot, a->eta});
      } else if (auto* w = std::get_if<charge::SendWithdraw>(&action)) {
        auto it = stations_.find(w->station);
        if (it != stations_.end()) tell(it->second, proto::ChargeAbort{w->request, agent(), "no answer to the award"});
      } else if (auto* arrived = std::get_if<charge::SendArrived>(&action)) {
        tell(spot_, proto::ChargeArrived{arrived->request, agent(), config_.client,
                                         config_.robot.model->battery.charge_rate});
      } else if (auto* abort = std::get_if<charge::SendAbort>(&action)) {
        tell(spot_, proto::ChargeAbort{abort->request, agent(), abort->reason});
        if (spot_) demonitor(spot_.address());
        spot_ = nullptr;
      } else if (std::get_if<charge::Granted>(&action)) {
        send(config_.host, proto::ChargeNeeded{accepted_, level_, reason_});
        report();
      } else if (auto* f = std::get_if<charge::Finished>(&action)) {
        if (spot_) demonitor(spot_.address());
        spot_ = nullptr;
        report();
        send(config_.host, proto::ChargeFinished{f->request, f->full, level_});
      } else if (auto* log = std::get_if<charge::Log>(&action)) {
        milestone(*log);
      } else if (auto* note = std::get_if<charge::Note>(&action)) {
        say(note->text);
      }
    }
    // A session that ended without a spot (no offer) tells the robot too: it would stay busy otherwise.
    if (session_.active() != reported_active_) report();
  }

  void milestone(const planning::charge::Log& log) {
    using M = planning::charge::Milestone;
    history::Event e;
    e.robot = agent();
    e.name = session_.request();
    e.battery = level_;
    switch (log.milestone) {
      case M::requested:
        e.kind = history::Kind::charge_requested;
        e.reason = reason_;
        e.value = reach_;
        break;
      case M::completed:
      case M::aborted:
      case M::no_offer:
        e.kind = history::Kind::charge_ended;
        e.ok = log.milestone == M::completed;
        e.reason = log.milestone == M::no_offer ? "no_offer" : log.milestone == M::completed ? "full" : "aborted";
        e.detail = log.detail;
        break;
      case M::granted:
      case M::arrived: return;  // the spot traces its reservation and occupation
    }
    trace(std::move(e));
  }

  void request_spots(const std::string& request) {
    this->request(services().directory, after(1.0), proto::FindStations{})
      .then(
        [this, request](const std::vector<proto::StationEntry>& stations) {
          if (request != session_.request() || session_.phase() != Session::Phase::bidding) return;
          const auto& model = *config_.robot.model;
          for (const auto& st : stations)
            tell(st.station, proto::ChargeRequest{request, agent(), config_.client, model.category, model.name, position_});
          session_.on_asked(request, stations.size());
        },
        [this](const caf::error& err) { say("The directory did not answer: " + to_string(err)); });
  }

  void check() {
    if (session_.active() || checking_) return;
    checking_ = true;
    request(services().directory, after(1.0), proto::FindStations{})
      .then(
        [this](const std::vector<proto::StationEntry>& stations) { evaluate(stations); },
        [this](const caf::error&) { checking_ = false; });
  }

  // The energy to the nearest station: priced with the world's paths, for the few stations that can be nearest
  // (planning/station_reach.hpp).
  struct StationPlans {
    std::vector<planning::Plan> plans;
    std::vector<double> bounds;  // reach over straight lines
    std::vector<bool> priced;
    planning::StartState start;
  };

  void evaluate(const std::vector<proto::StationEntry>& stations) {
    const planning::RobotModel& model = *config_.robot.model;
    auto candidates = std::make_shared<StationPlans>();
    candidates->start = planning::StartState{position_, airborne_, airborne_, level_};
    for (const auto& st : stations) {
      auto d = planning::decompose(model, {"lowBattery", {{st.name, st.position}}}, config_.robot.base, airborne_);
      if (!std::holds_alternative<planning::Plan>(d)) continue;
      candidates->plans.push_back(std::get<planning::Plan>(std::move(d)));
      planning::start_at_the_spot(model, candidates->plans.back(), position_, airborne_);
      candidates->bounds.push_back(planning::reach_bound(model, candidates->plans.back(), candidates->start));
    }
    if (candidates->plans.empty()) return decide(0.0);
    candidates->priced.assign(candidates->plans.size(), false);
    price(candidates, planning::stations_to_price_first(candidates->bounds), std::numeric_limits<double>::infinity());
  }

  void price(const std::shared_ptr<StationPlans>& candidates, const std::vector<std::size_t>& which, double reach) {
    if (which.empty()) return decide(std::isfinite(reach) ? reach : 0.0);
    proto::PlanLegs query{agent(), {}};
    for (std::size_t p : which) {
      candidates->priced[p] = true;
      for (const auto& leg : planning::motion_legs(candidates->plans[p], candidates->start))
        query.legs.push_back({leg.from, leg.to, leg.airborne});
    }
    request(services().world, after(2.0), std::move(query))
      .then(
        [this, candidates, which, reach](const proto::LegPlans& lp) mutable {
          std::size_t next_leg = 0;
          for (std::size_t p : which) {
            std::vector<planning::LegLength> lengths;
            const auto legs = planning::motion_legs(candidates->plans[p], candidates->start).size();
            for (std::size_t k = 0; k < legs; ++k, ++next_leg) {
              const auto& l = lp.legs.at(next_leg);
              lengths.push_back({l.reachable, l.length, l.reason});
            }
            reach = std::min(reach, planning::reach_energy(*config_.robot.model, candidates->plans[p], candidates->start,
                                                           lengths));
          }
          price(candidates, planning::stations_to_price_next(candidates->bounds, candidates->priced, reach), reach);
        },
        [this](const caf::error&) { decide(0.0); });
  }

  void decide(double reach) {
    checking_ = false;
    if (level_ <= 0.0) return;  // an empty robot cannot reach a spot: it is out of service
    reach_ = reach;
    const auto verdict = planning::check_battery(level_, reach, remaining_, config_.rule, wanted_);
    // A landed UAV that cannot fly to any station stays where it is, safe, rather than fall on the way.
    const bool stranded = config_.robot.model->category == planning::Category::uav && !airborne_ &&
                          !run_context().sabotage.uav_ignores_reach &&
                          verdict != planning::BatteryVerdict::ok && reach >= level_;
    if (stranded) {
      wanted_ = 0.0;
      if (!stranded_) {
        say("Battery " + fmt(level_) + " %: no station in reach (" + fmt(reach) + " % to the nearest); staying here");
        history::Event e;
        e.kind = history::Kind::out_of_reach;
        e.robot = agent();
        e.battery = level_;
        e.value = reach;
        e.detail = "no charging station in reach: it stays where it landed";
        trace(std::move(e));
      }
      stranded_ = true;
      return;
    }
    stranded_ = false;
    const double wanted = wanted_;
    wanted_ = 0.0;  // one check answers a shortage
    if (verdict == planning::BatteryVerdict::ok) return;
    reason_ = std::string{planning::to_string(verdict)};
    if (verdict == planning::BatteryVerdict::short_for_work)
      say("Battery " + fmt(level_) + " % (" + reason_ + ": declined work needing " + fmt(wanted) +
          " %); charging between missions");
    else
      say("Battery " + fmt(level_) + " % (" + reason_ + ": reach " + fmt(reach) + " %, mission " + fmt(remaining_) +
          " %); requesting a charging spot");
    carry_out(session_.begin(reason_, now()));
    report();
  }

  double travel_speed() const {
    for (const auto& [name, spec] : config_.robot.model->atomic_tasks)
      if (planning::is_travel(spec.action)) return spec.estimate_speed;
    return 0.0;
  }

  void release_handles() override {
    config_ = {};
    stations_.clear();
    spot_ = nullptr;
    accepted_ = {};
  }

  BatteryConfig config_;
  double level_;
  proto::Position position_;
  bool airborne_ = false;
  double remaining_ = 0.0;
  double wanted_ = 0.0;  // [%] work declined for the battery, for the next check
  bool checking_ = false;
  bool stranded_ = false;  // a landed UAV with no station in reach (said once)
  bool reported_active_ = false;  // what the robot was last told of the session
  double reach_ = 0.0;     // [%] the energy to the nearest spot, as the last check estimated it
  std::string reason_;
  Session session_;
  std::map<std::string, proto::ChargingStation> stations_;
  proto::ChargingSpot spot_;
  proto::ChargeAccept accepted_;
};

} // namespace

proto::BatteryModule spawn_battery_manager(caf::actor_system& sys, Environment env, BatteryConfig config) {
  return spawn_counted<BatteryManager>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
