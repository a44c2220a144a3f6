#pragma once
// Directory actor (replaces the original's UDP broadcast).
//   receives: RegisterRobot, RegisterStation, RegisterOwner, AgentStatus, FindRobots, FindStations, FindOwner,
//             DirectorySnapshot, LastStatus
//   replies:  bool (registration), RobotEntry / StationEntry / OwnerEntry / AgentStatus lists, sorted by name
//   owns:     the table of agents and their latest status (soft state: statuses and periodic registrations
//             rebuild it after a restart); monitors each, drops it when it goes down
//   supervised by: the services supervisor, behind a stable front (actors/service_front.hpp)

#include "actors/actor_base.hpp"

namespace hemuro::actors {

proto::Directory spawn_directory(caf::actor_system& sys, Environment env);

} // namespace hemuro::actors
