#pragma once
// Charging station (thesis 4.2.2) and its spots, each spot its own actor.
//
// Station
//   receives: ChargeRequest, ChargeAward (from robots); SpotChanged (from its spots); InjectFault; its
//             refresh timer
//   sends:    ChargeBid | ChargeRefusal, ChargeAccept | ChargeRefusal; ReserveSpot to a spot
//   owns:     its view of which spot is free; registers with the directory every refresh period
//   supervises: its spots, all for one (linked: a spot that crashes takes the station and its other
//             spots down with it, and the station's supervisor starts them afresh, since they share the
//             station's view of what is free)
// Spot
//   receives: ReserveSpot (station), ChargeArrived, ChargeAbort (robot); its expiry and charge timers
//   sends:    ChargeBattery to the world every charge tick, ChargeComplete; SpotChanged to the station;
//             traces of its reservation
//   owns:     its SpotReservation; monitors the holding robot and frees itself when it goes down,
//             when the reservation expires, or when charging completes

#include "actors/actor_base.hpp"
#include "planning/charging.hpp"

#include <atomic>
#include <memory>
#include <vector>

namespace hemuro::actors {

struct StationConfig {
  std::string name;
  planning::Position position;
  double fixed_cost = 0.0;                 // added to every offer
  std::vector<planning::SpotSpec> spots;   // positions resolved, names unique within the station
  double arrival_margin = 30.0;            // [s] past the robot's ETA before a reservation expires
  double charge_tick = 1.0;                // [s]
  double refresh_period = 5.0;             // [s] between registrations with the directory
  // Non-null: it runs on another node, and this one stands by while the flag is set (actors/supervisor.hpp).
  std::shared_ptr<const std::atomic<bool>> standby;
};

proto::ChargingStation spawn_charging_station(caf::actor_system& sys, Environment env, StationConfig config);

} // namespace hemuro::actors
