#pragma once
// Directory actor (replaces the original's UDP broadcast).
//   receives: RegisterRobot, RegisterStation, AgentStatus, FindRobots, FindStations, DirectorySnapshot, LastStatus
//   replies:  bool (registration), RobotEntry / StationEntry / AgentStatus lists, sorted by name
//   owns:     the table of agents and their latest status; monitors each, drops it when it goes down
//   supervised by: the runtime (a service)

#include "actors/actor_base.hpp"

namespace hemuro::actors {

proto::Directory spawn_directory(caf::actor_system& sys, Environment env);

} // namespace hemuro::actors
