#pragma once
// Charging (thesis 4.1.5.1 and 4.2.2): a robot auctions its need for a spot
// among the charging stations; the nearest free compatible spot wins.
//
//   robot (battery manager)              station                      spot
//     |--- ChargeRequest ------------------->|                            |   charge bid window (5 s), robot's timer
//     |<-- ChargeBid(spot, cost) | ChargeRefusal                          |
//     |        window closes: the robot takes the cheapest bid (nearest spot)
//     |--- ChargeAward --------------------->|--- ReserveSpot ---------->|   award window (2 s), robot's timer
//     |--- ChargeAbort (withdraw) ---------->|--- ChargeAbort ---------->|   no answer in the award window: whatever
//     |                                      |                            |   the station reserved for it is freed
//     |<-- ChargeAccept(spot, position) -----|<-- SpotReserved | refusal -|   reserved until ETA + margin
//     |        the robot drives there (its lowBattery sequence)           |
//     |--- ChargeArrived ------------------------------------------------>|   expired reservation: refused; sent
//     |                                                                   |   again every 5 s until the battery
//     |                                                                   |   rises (a repeated one is ignored)
//     |        the spot charges the robot's battery in the world every tick (ChargeBattery)
//     |<-- ChargeComplete --------------------------------------------------|   full: the spot is free again
//     |--- ChargeAbort ---------------------------------------------------->|   the robot gives up: the spot is free
//                                            |<-- SpotChanged(free) -----|   every change, to the station's view
// The spot also frees itself when its reservation expires, when the robot's
// actor goes down, or when the robot is no longer at the spot while it
// charges, so neither a failing robot nor a lost message leaks a spot.

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

struct ChargeRequest;
struct ChargeBid;
struct ChargeRefusal;
struct ChargeAward;
struct ChargeAccept;
struct ChargeArrived;
struct ChargeComplete;
struct ChargeAbort;
struct ReserveSpot;
struct SpotReserved;
struct SpotChanged;

// The robot's side (its battery manager).
using ChargingClient = caf::typed_actor<caf::reacts_to<ChargeBid>, caf::reacts_to<ChargeRefusal>,
                                        caf::reacts_to<ChargeAccept>, caf::reacts_to<ChargeComplete>>;

using ChargingSpot = caf::typed_actor<caf::replies_to<ReserveSpot>::with<SpotReserved>, caf::reacts_to<ChargeArrived>,
                                      caf::reacts_to<ChargeAbort>>;

using ChargingStation =
  caf::typed_actor<caf::reacts_to<ChargeRequest>, caf::reacts_to<ChargeAward>, caf::reacts_to<ChargeAbort>>;

// Within a station: each spot tells its station when it becomes free or taken.
using SpotObserver = caf::typed_actor<caf::reacts_to<SpotChanged>>;

struct ChargeRequest {
  std::string request;       // unique per request, e.g. "Thor#3"
  std::string robot_name;
  ChargingClient robot;
  Category category = Category::ugv;
  std::string model;
  Position position;         // where the robot is now [m]
};

struct ChargeBid {
  std::string request;
  std::string station_name;
  ChargingStation station;
  std::string spot_name;
  Position spot_position;
  double cost = 0.0;         // station's fixed cost + planar distance robot -> spot [m]
};

struct ChargeRefusal {
  std::string request;
  std::string station_name;
  std::string reason;        // "no free spot for ugv/rosbot2", "spot taken meanwhile", ...
};

struct ChargeAward {
  std::string request;
  std::string robot_name;
  ChargingClient robot;
  std::string spot_name;
  double eta = 0.0;          // [s] the robot's estimate of its travel time to the spot
};

struct ChargeAccept {
  std::string request;
  std::string station_name;
  std::string spot_name;
  ChargingSpot spot;
  Position spot_position;
  double rate = 0.0;         // [%/s] this spot's supply limit (0: the robot's own rate)
  double reserved_until = 0.0; // [s] simulated time the spot waits until
};

struct ChargeArrived {
  std::string request;
  std::string robot_name;
  ChargingClient robot;
  double rate = 0.0;         // [%/s] the robot model's charge rate
};

struct ChargeComplete {
  std::string request;
  std::string spot_name;
  bool full = true;          // false: the session ended early (the spot refused the arrival)
  std::string reason;
};

struct ChargeAbort {
  std::string request;
  std::string robot_name;
  std::string reason;
};

// Station -> spot, within the station.
struct ReserveSpot {
  std::string request;
  std::string robot_name;
  ChargingClient robot;
  double expires_at = 0.0;   // [s] simulated
};

struct SpotReserved {
  bool reserved = false;
  std::string reason;
};

struct SpotChanged {
  std::string spot_name;
  bool free = true;
  std::string robot_name;    // holder when not free
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeRequest& x) {
  return f(caf::meta::type_name("ChargeRequest"), x.request, x.robot_name, x.robot, x.category, x.model, x.position);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeBid& x) {
  return f(caf::meta::type_name("ChargeBid"), x.request, x.station_name, x.station, x.spot_name, x.spot_position,
           x.cost);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeRefusal& x) {
  return f(caf::meta::type_name("ChargeRefusal"), x.request, x.station_name, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeAward& x) {
  return f(caf::meta::type_name("ChargeAward"), x.request, x.robot_name, x.robot, x.spot_name, x.eta);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeAccept& x) {
  return f(caf::meta::type_name("ChargeAccept"), x.request, x.station_name, x.spot_name, x.spot, x.spot_position,
           x.rate, x.reserved_until);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeArrived& x) {
  return f(caf::meta::type_name("ChargeArrived"), x.request, x.robot_name, x.robot, x.rate);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeComplete& x) {
  return f(caf::meta::type_name("ChargeComplete"), x.request, x.spot_name, x.full, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeAbort& x) {
  return f(caf::meta::type_name("ChargeAbort"), x.request, x.robot_name, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ReserveSpot& x) {
  return f(caf::meta::type_name("ReserveSpot"), x.request, x.robot_name, x.robot, x.expires_at);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, SpotReserved& x) {
  return f(caf::meta::type_name("SpotReserved"), x.reserved, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, SpotChanged& x) {
  return f(caf::meta::type_name("SpotChanged"), x.spot_name, x.free, x.robot_name);
}

} // namespace hemuro::proto
