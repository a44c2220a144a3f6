#include "actors/charging_station.hpp"

#include <caf/atom.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>

namespace hemuro::actors {

namespace {

using expire_atom = caf::atom_constant<caf::atom("expire")>;
using charge_atom = caf::atom_constant<caf::atom("charge")>;

std::string fmt2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

using SpotIface = proto::ChargingSpot::extend<caf::reacts_to<expire_atom, std::string>,
                                              caf::reacts_to<charge_atom, std::string>>;

class SpotActor : public ActorBase<SpotIface> {
public:
  SpotActor(caf::actor_config& cfg, Environment env, planning::SpotSpec spec, proto::SpotObserver station,
            double charge_tick)
    : ActorBase(cfg, std::move(env), ActorKind::spot, spec.name), spec_(std::move(spec)),
      station_(std::move(station)), tick_(charge_tick) {}

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& down) {
      if (holder_ && holder_.address() == down.source) free_spot("robot " + reservation_.robot() + " went down");
    });
    return {
      [this](const proto::ReserveSpot& r) -> proto::SpotReserved {
        reservation_.expire(now());
        if (!reservation_.reserve(r.robot_name, r.request, r.expires_at))
          return {false, "spot " + spec_.name + " is taken by " + reservation_.robot()};
        holder_ = r.robot;
        monitor(holder_);
        delayed_send(this, after(r.expires_at - now()), expire_atom::value, r.request);
        say("Reserved for " + r.robot_name + " until " + fmt2(r.expires_at) + " s");
        send(station_, proto::SpotChanged{spec_.name, false, r.robot_name});
        return {true, {}};
      },
      [this](const proto::ChargeArrived& a) {
        if (!reservation_.arrive(a.request)) {
          send(a.robot, proto::ChargeComplete{a.request, spec_.name, false,
                                              "no reservation for request " + a.request + " (expired or taken)"});
          return;
        }
        level_ = a.battery;
        rate_ = spec_.max_rate > 0 ? std::min(spec_.max_rate, a.rate) : a.rate;
        say(a.robot_name + " docked at " + fmt2(a.battery) + " %; charging at " + fmt2(rate_) + " %/s");
        delayed_send(this, after(tick_), charge_atom::value, a.request);
      },
      [this](const proto::ChargeAbort& a) {
        if (a.request == reservation_.request()) free_spot(a.robot_name + " aborted: " + a.reason);
      },
      [this](expire_atom, const std::string& request) {
        if (request == reservation_.request() && reservation_.expire(now())) {
          say("Reservation of " + request + " expired; the spot is free");
          release_holder();
          send(station_, proto::SpotChanged{spec_.name, true, {}});
        }
      },
      [this](charge_atom, const std::string& request) {
        if (request != reservation_.request() || reservation_.state() != planning::SpotReservation::State::occupied)
          return;
        const double amount = std::min(rate_ * tick_, 100.0 - level_);
        level_ += amount;
        send(holder_, proto::ChargeDelivered{request, amount});
        if (level_ >= 100.0 - 1e-9) {
          send(holder_, proto::ChargeComplete{request, spec_.name, true, {}});
          free_spot("charging of " + reservation_.robot() + " complete");
        } else {
          delayed_send(this, after(tick_), charge_atom::value, request);
        }
      },
    };
  }

private:
  void release_holder() {
    if (holder_) demonitor(holder_.address());
    holder_ = nullptr;
  }

  void free_spot(const std::string& why) {
    if (!reservation_.release(reservation_.request())) return;
    say("Free again: " + why);
    release_holder();
    send(station_, proto::SpotChanged{spec_.name, true, {}});
  }

  planning::SpotSpec spec_;
  proto::SpotObserver station_;
  double tick_;
  planning::SpotReservation reservation_;
  proto::ChargingClient holder_;
  double level_ = 0.0;
  double rate_ = 0.0;
};

using StationIface = proto::ChargingStation::extend_with<proto::SpotObserver>;

class StationActor : public ActorBase<StationIface> {
public:
  StationActor(caf::actor_config& cfg, Environment env, StationConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::station, config.name), config_(std::move(config)) {}

  behavior_type make_behavior() override {
    for (const auto& spec : config_.spots) {
      planning::SpotSpec named = spec;
      named.name = config_.name + "/" + spec.name;
      auto handle = spawn_counted<SpotActor>(*this, env(), named, caf::actor_cast<proto::SpotObserver>(this),
                                             config_.charge_tick);
      link_to(handle);
      spots_.emplace(named.name, Spot{named, handle, true});
    }
    const proto::StationEntry entry{config_.name, config_.position, caf::actor_cast<proto::ChargingStation>(this)};
    request(services().directory, after(5.0), proto::RegisterStation{entry})
      .then([this](bool ok) { if (!ok) say("The directory refused the name " + config_.name); },
            [this](const caf::error&) { say("The directory did not answer the registration"); });
    return {
      [this](const proto::ChargeRequest& r) { on_request(r); },
      [this](const proto::ChargeAward& a) { on_award(a); },
      [this](const proto::SpotChanged& c) {
        auto it = spots_.find(c.spot_name);
        if (it != spots_.end()) it->second.free = c.free;
      },
    };
  }

private:
  struct Spot {
    planning::SpotSpec spec;
    proto::ChargingSpot handle;
    bool free = true;
  };

  const Spot* nearest_free(const proto::ChargeRequest& r, const std::string& except = {}) const {
    const Spot* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const auto& [name, spot] : spots_) {
      if (!spot.free || name == except || !planning::spot_accepts(spot.spec, r.category, r.model)) continue;
      const double d = planning::distance_2d(r.position, spot.spec.position);
      if (d < best_d) {
        best_d = d;
        best = &spot;
      }
    }
    return best;
  }

  void on_request(const proto::ChargeRequest& r) {
    say("Received a charging request from " + r.robot_name);
    // Requests never awarded (the robot chose another station) are forgotten after a while.
    for (auto it = requests_.begin(); it != requests_.end();)
      it = now() - it->second.time > kRequestMemory ? requests_.erase(it) : std::next(it);
    requests_[r.request] = Request{r, now()};
    const Spot* spot = nearest_free(r);
    if (!spot) {
      send(r.robot, proto::ChargeRefusal{r.request, config_.name,
                                         "no free spot for " + std::string{planning::to_string(r.category)} + "/" +
                                           r.model});
      return;
    }
    say("Available charging spot! Informing " + r.robot_name);
    send(r.robot, proto::ChargeBid{r.request, config_.name, caf::actor_cast<proto::ChargingStation>(this),
                                   spot->spec.name, spot->spec.position,
                                   planning::spot_offer_cost(config_.fixed_cost, r.position, spot->spec.position)});
  }

  void on_award(const proto::ChargeAward& a) {
    auto req = requests_.find(a.request);
    if (req == requests_.end()) {
      send(a.robot, proto::ChargeRefusal{a.request, config_.name, "unknown request"});
      return;
    }
    const proto::ChargeRequest r = req->second.request;
    requests_.erase(req);
    auto it = spots_.find(a.spot_name);
    const Spot* spot = (it != spots_.end() && it->second.free) ? &it->second : nearest_free(r);
    if (!spot) {
      send(a.robot, proto::ChargeRefusal{a.request, config_.name, "spot taken meanwhile"});
      return;
    }
    reserve(spot->spec.name, r, a.eta);
  }

  void reserve(const std::string& spot_name, const proto::ChargeRequest& r, double eta) {
    const Spot& spot = spots_.at(spot_name);
    const double expires = now() + eta + config_.arrival_margin;
    request(spot.handle, after(1.0), proto::ReserveSpot{r.request, r.robot_name, r.robot, expires})
      .then(
        [this, r, spot_name, expires](const proto::SpotReserved& res) {
          const Spot& s = spots_.at(spot_name);
          if (!res.reserved) {
            send(r.robot, proto::ChargeRefusal{r.request, config_.name, res.reason});
            return;
          }
          send(r.robot, proto::ChargeAccept{r.request, config_.name, spot_name, s.handle, s.spec.position,
                                            s.spec.max_rate, expires});
        },
        [this, r](const caf::error&) {
          send(r.robot, proto::ChargeRefusal{r.request, config_.name, "spot did not answer"});
        });
  }

  struct Request {
    proto::ChargeRequest request;
    double time = 0.0;  // [s] when it came
  };
  static constexpr double kRequestMemory = 600.0;  // [s]

  StationConfig config_;
  std::map<std::string, Spot> spots_;
  std::map<std::string, Request> requests_;
};

} // namespace

proto::ChargingStation spawn_charging_station(caf::actor_system& sys, Environment env, StationConfig config) {
  return spawn_counted<StationActor>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
