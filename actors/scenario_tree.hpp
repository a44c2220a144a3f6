#pragma once
// The supervision tree of a scenario, below the run's driver:
//
//   scenario (one for one)
//     ├─ services (one for one) ── directory, logger      behind their stable fronts
//     ├─ stations (one for one) ── station ── spots       a station and its spots are all for one
//     ├─ fleet    (one for one) ── robot agent ── modules  an agent restarts its modules one for one
//     └─ owners   (one for one) ── mission owner           restarted from its journal
//
// A child that ends abnormally is restarted after the restart delay; a
// supervisor whose children crash more than its intensity allows ends itself,
// and its parent restarts it with all its children; when the scenario
// supervisor gives up, the run ends (end reason supervision_gave_up).

#include "actors/charging_station.hpp"
#include "actors/logger.hpp"
#include "actors/mission_owner.hpp"
#include "actors/robot_agent.hpp"
#include "actors/supervisor.hpp"

namespace hemuro::actors {

struct Intensity {
  int restarts = 5;       // allowed ...
  double period = 60.0;   // ... within this many seconds [s]
};

struct SupervisionConfig {
  Intensity scenario{3, 60.0};
  Intensity services{5, 60.0};
  Intensity stations{5, 60.0};
  Intensity fleet{10, 60.0};
  Intensity owners{5, 60.0};
  double restart_delay = 1.0;  // [s]
};

struct ScenarioTree {
  std::vector<StationConfig> stations;
  std::vector<RobotAgentConfig> robots;
  std::vector<OwnerConfig> owners;
  caf::actor directory_front;   // where the directory's incarnations are announced
  caf::actor logger_front;
  LoggerSinks sinks;
  SupervisionConfig supervision;
  bool defer_owners = false;    // the owners start on start_deferred_atom to the root (a world node's)
};

Supervisor spawn_scenario_supervisor(caf::actor_system& sys, Environment env, ScenarioTree tree);

// A fleet supervisor on its own, the root of a robots node (cluster/robots_node.hpp): the same robot
// agents under the same one-for-one supervision as in the scenario tree; when it gives up, it ends.
Supervisor spawn_fleet_supervisor(caf::actor_system& sys, Environment env, std::vector<RobotAgentConfig> robots,
                                  const SupervisionConfig& supervision);

// A station supervisor on its own, on a node that hosts charging stations: the same one-for-one supervision.
Supervisor spawn_station_supervisor(caf::actor_system& sys, Environment env, std::vector<StationConfig> stations,
                                    const SupervisionConfig& supervision);

// An owner supervisor on its own, on a node that hosts mission owners: the same one-for-one supervision.
Supervisor spawn_owner_supervisor(caf::actor_system& sys, Environment env, std::vector<OwnerConfig> owners,
                                  const SupervisionConfig& supervision);

} // namespace hemuro::actors
