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

using refresh_atom = caf::atom_constant<caf::atom("refresh")>;

using SpotIface = proto::ChargingSpot::extend_with<proto::FaultTarget>::extend<
  caf::reacts_to<expire_atom, std::string>, caf::reacts_to<charge_atom, std::string>>;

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
        reservation_.expire(now() + 1e-6);
        if (!reservation_.reserve(r.robot_name, r.request, r.expires_at))
          return {false, "spot " + spec_.name + " is taken by " + reservation_.robot()};
        holder_ = r.robot;
        holder_name_ = r.robot_name;
        monitor(holder_);
        delayed_send(this, after(r.expires_at - now()), expire_atom::value, r.request);
        say("Reserved for " + r.robot_name + " until " + fmt2(r.expires_at) + " s");
        trace_spot(history::Kind::spot_reserved, r.request, {}, r.expires_at);
        send(station_, proto::SpotChanged{spec_.name, false, r.robot_name});
        return {true, {}};
      },
      [this](const proto::ChargeArrived& a) {
        // Arrived twice (a repeated message): it charges already.
        if (a.request == reservation_.request() && reservation_.state() == planning::SpotReservation::State::occupied)
          return;
        if (!reservation_.arrive(a.request)) {
          tell(a.robot, proto::ChargeComplete{a.request, spec_.name, false,
                                              "no reservation for request " + a.request + " (expired or taken)"});
          return;
        }
        rate_ = spec_.max_rate > 0 ? std::min(spec_.max_rate, a.rate) : a.rate;
        say(a.robot_name + " docked; charging at " + fmt2(rate_) + " %/s");
        trace_spot(history::Kind::spot_occupied, a.request, {}, 0.0);
        delayed_send(this, after(tick_), charge_atom::value, a.request);
      },
      [this](const proto::InjectFault& f) { crash(f); },
      [this](const proto::ChargeAbort& a) {
        if (a.request == reservation_.request()) free_spot(a.robot_name + " aborted: " + a.reason);
      },
      [this](expire_atom, const std::string& request) {
        if (request == reservation_.request() && reservation_.expire(now() + 1e-6)) {
          say("Reservation of " + request + " expired; the spot is free");
          trace_spot(history::Kind::spot_released, request, "expired", 0.0);
          release_holder();
          send(station_, proto::SpotChanged{spec_.name, true, {}});
        }
      },
      [this](charge_atom, const std::string& request) {
        if (request != reservation_.request() || reservation_.state() != planning::SpotReservation::State::occupied)
          return;
        // Energy goes into the robot's battery, which the world holds.
        this->request(services().world, after(tick_), proto::ChargeBattery{reservation_.robot(), rate_ * tick_})
          .then(
            [this, request](const proto::BatteryReading& reading) {
              if (request != reservation_.request() ||
                  reservation_.state() != planning::SpotReservation::State::occupied)
                return;
              if (planning::distance_2d(reading.position, spec_.position) > kPresence) {
                free_spot(reservation_.robot() + " is no longer at the spot");
                return;
              }
              if (reading.level >= 100.0 - 1e-9) {
                tell(holder_, proto::ChargeComplete{request, spec_.name, true, {}});
                if (run_context().sabotage.spot_never_frees) return;
                free_spot("charging of " + reservation_.robot() + " complete");
              } else {
                delayed_send(this, after(tick_), charge_atom::value, request);
              }
            },
            [this, request](const caf::error&) { delayed_send(this, after(tick_), charge_atom::value, request); });
      },
    };
  }

private:
  void trace_spot(history::Kind kind, const std::string& request, const std::string& reason, double value) {
    history::Event e;
    e.kind = kind;
    e.robot = holder_name_;
    e.name = request;
    e.station = spec_.name;
    e.reason = reason;
    e.value = value;
    trace(std::move(e));
  }

  void release_holder() {
    if (holder_) demonitor(holder_.address());
    holder_ = nullptr;
    holder_name_.clear();
  }

  void free_spot(const std::string& why) {
    const std::string request = reservation_.request();
    if (!reservation_.release(request)) return;
    say("Free again: " + why);
    trace_spot(history::Kind::spot_released, request, why, 0.0);
    release_holder();
    send(station_, proto::SpotChanged{spec_.name, true, {}});
  }

  planning::SpotSpec spec_;
  void release_handles() override {
    station_ = nullptr;
    holder_ = nullptr;
  }

  proto::SpotObserver station_;
  double tick_;
  planning::SpotReservation reservation_;
  static constexpr double kPresence = 1.0;  // [m] a robot farther than this from the spot is not on it

  proto::ChargingClient holder_;
  std::string holder_name_;
  double rate_ = 0.0;
};

using StationIface =
  proto::ChargingStation::extend_with<proto::SpotObserver, proto::FaultTarget>::extend<caf::reacts_to<refresh_atom>>;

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
      monitor(handle);
      spots_.emplace(named.name, Spot{named, handle, true});
    }
    // All for one: a spot that went down takes the station down with it, and the station's
    // supervisor starts it afresh with all its spots (they share the station's view of what is free).
    set_down_handler([this](const caf::down_msg& d) {
      for (const auto& [name, spot] : spots_)
        if (spot.handle.address() == d.source)
          quit(caf::make_error(caf::sec::runtime_error, "spot " + name + " went down: " + to_string(d.reason)));
    });
    register_with_directory();
    return {
      [this](refresh_atom) { register_with_directory(); },
      [this](const proto::InjectFault& f) { inject(f); },
      [this](const proto::ChargeRequest& r) { on_request(r); },
      [this](const proto::ChargeAward& a) { on_award(a); },
      [this](const proto::ChargeAbort& a) {
        // The robot withdraws an award it never heard back on: free what was reserved for it.
        auto it = reserved_.find(a.request);
        if (it == reserved_.end()) return;
        auto spot = spots_.find(it->second);
        if (spot != spots_.end()) send(spot->second.handle, a);
        reserved_.erase(it);
      },
      [this](const proto::SpotChanged& c) {
        auto it = spots_.find(c.spot_name);
        if (it != spots_.end()) it->second.free = c.free;
        if (c.free) std::erase_if(reserved_, [&](const auto& kv) { return kv.second == c.spot_name; });
      },
    };
  }

private:
  struct Spot {
    planning::SpotSpec spec;
    proto::ChargingSpot handle;
    bool free = true;
  };

  // Soft state in the directory: registered again every refresh period, so a restarted directory learns it.
  void register_with_directory() {
    const proto::StationEntry entry{config_.name, config_.position, caf::actor_cast<proto::ChargingStation>(this)};
    request(services().directory, after(5.0), proto::RegisterStation{entry})
      .then([this](bool ok) { if (!ok) say("The directory refused the name " + config_.name); },
            [this](const caf::error&) { say("The directory did not answer the registration"); });
    delayed_send(this, after(config_.refresh_period), refresh_atom::value);
  }

  void inject(const proto::InjectFault& f) {
    if (f.target == config_.name) {
      say("Fault injected: crash");
      crash(f);
    }
    auto it = spots_.find(f.target);
    if (it == spots_.end()) return say("No spot named '" + f.target + "'");
    say("Fault injected into " + f.target + ": " + std::string{proto::to_string(f.kind)});
    if (f.kind == proto::FaultKind::kill) send_exit(it->second.handle, caf::exit_reason::kill);
    else send(caf::actor_cast<proto::FaultTarget>(it->second.handle), f);
  }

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
      tell(r.robot, proto::ChargeRefusal{r.request, config_.name,
                                         "no free spot for " + std::string{planning::to_string(r.category)} + "/" +
                                           r.model});
      return;
    }
    say("Available charging spot! Informing " + r.robot_name);
    tell(r.robot, proto::ChargeBid{r.request, config_.name, caf::actor_cast<proto::ChargingStation>(this),
                                   spot->spec.name, spot->spec.position,
                                   planning::spot_offer_cost(config_.fixed_cost, r.position, spot->spec.position)});
  }

  void on_award(const proto::ChargeAward& a) {
    if (awarded_.count(a.request)) return;  // awarded twice (a repeated message): reserved, or being reserved
    auto req = requests_.find(a.request);
    if (req == requests_.end()) {
      tell(a.robot, proto::ChargeRefusal{a.request, config_.name, "unknown request"});
      return;
    }
    const proto::ChargeRequest r = req->second.request;
    requests_.erase(req);
    awarded_[a.request] = now();
    for (auto it = awarded_.begin(); it != awarded_.end();)
      it = now() - it->second > kRequestMemory ? awarded_.erase(it) : std::next(it);
    auto it = spots_.find(a.spot_name);
    const Spot* spot = (it != spots_.end() && it->second.free) ? &it->second : nearest_free(r);
    if (!spot) {
      tell(a.robot, proto::ChargeRefusal{a.request, config_.name, "spot taken meanwhile"});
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
            tell(r.robot, proto::ChargeRefusal{r.request, config_.name, res.reason});
            return;
          }
          reserved_[r.request] = spot_name;
          tell(r.robot, proto::ChargeAccept{r.request, config_.name, spot_name, s.handle, s.spec.position,
                                            s.spec.max_rate, expires});
        },
        [this, r](const caf::error&) {
          tell(r.robot, proto::ChargeRefusal{r.request, config_.name, "spot did not answer"});
        });
  }

  struct Request {
    proto::ChargeRequest request;
    double time = 0.0;  // [s] when it came
  };
  static constexpr double kRequestMemory = 600.0;  // [s]
  std::map<std::string, double> awarded_;          // requests awarded here, and when: a repeated award changes nothing

  StationConfig config_;
  void release_handles() override {
    spots_.clear();
    requests_.clear();
  }

  std::map<std::string, Spot> spots_;
  std::map<std::string, Request> requests_;
  std::map<std::string, std::string> reserved_;  // request -> the spot reserved for it
};

} // namespace

proto::ChargingStation spawn_charging_station(caf::actor_system& sys, Environment env, StationConfig config) {
  return spawn_counted<StationActor>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
