#pragma once
// Charging station (thesis 4.2.2) and its spots, each spot its own actor.
//
// Station
//   receives: ChargeRequest, ChargeAward (from robots); SpotChanged (from its spots)
//   sends:    ChargeBid | ChargeRefusal, ChargeAccept | ChargeRefusal; ReserveSpot to a spot
//   owns:     its view of which spot is free; registers with the directory
//   supervises: its spots (linked: they end with it)
// Spot
//   receives: ReserveSpot (station), ChargeArrived, ChargeAbort (robot); its expiry and charge timers
//   sends:    ChargeDelivered every charge tick, ChargeComplete; SpotChanged to the station
//   owns:     its SpotReservation; monitors the holding robot and frees itself when it goes down,
//             when the reservation expires, or when charging completes

#include "actors/actor_base.hpp"
#include "planning/charging.hpp"

#include <vector>

namespace hemuro::actors {

struct StationConfig {
  std::string name;
  planning::Position position;
  double fixed_cost = 0.0;                 // added to every offer
  std::vector<planning::SpotSpec> spots;   // positions resolved, names unique within the station
  double arrival_margin = 30.0;            // [s] past the robot's ETA before a reservation expires
  double charge_tick = 1.0;                // [s]
};

proto::ChargingStation spawn_charging_station(caf::actor_system& sys, Environment env, StationConfig config);

} // namespace hemuro::actors
