#pragma once
// Fleet supervisor: the root of the supervision tree below the services.
//   spawns:   every charging station, robot agent and mission owner of the scenario
//   receives: down messages of all of them; its restart timer
//   restarts: a robot agent or a station that went down abnormally (one-for-one, at most
//             `max_restarts` each within `restart_window`); a restarted robot resumes from the last
//             status the directory had of it (pose from the world, battery level). Mission owners are
//             not restarted: their missions are then counted as lost (durable ownership comes later).
//   ends:     everything it spawned when it is told to exit

#include "actors/charging_station.hpp"
#include "actors/mission_owner.hpp"
#include "actors/robot_agent.hpp"

#include <functional>

namespace hemuro::actors {

struct FleetConfig {
  std::vector<StationConfig> stations;
  std::vector<RobotAgentConfig> robots;
  std::vector<OwnerConfig> owners;
  int max_restarts = 3;
  double restart_window = 300.0;  // [s]
  double restart_delay = 1.0;     // [s] before a restart
};

using FleetSupervisor = caf::typed_actor<caf::reacts_to<caf::atom_constant<caf::atom("restart")>, std::string>>;

// `on_owner_down(name)` is called (in the supervisor's context) when an owner goes down.
FleetSupervisor spawn_fleet_supervisor(caf::actor_system& sys, Environment env, FleetConfig config,
                                       std::function<void(const std::string&)> on_owner_down = {});

} // namespace hemuro::actors
