#pragma once
// `hemuro check`'s look at the work, beyond the syntax: every place a run will send a robot must be
// one that a robot able to go there can reach. On the occupancy grid each ground robot's body plans
// on (physics/free_space.hpp), with the Bullet backend (and the ros backend's model of an SDF world):
//   - every goal of every mission, by a robot of a model that can do the mission's task (and that its
//     categories, models or assign allow), driving from that robot's start;
//   - every robot's start (free for its footprint) and base (reachable from its start);
//   - every charging spot, by a robot that the spot charges.
// A flying robot reaches any point inside the world's geometry, as does any robot of the kinematic
// backend (which drives straight lines); nothing may lie outside it (beyond the grids' padding).

#include "config/config_error.hpp"
#include "planning/position.hpp"
#include "runtime/prepared_run.hpp"

#include <vector>

namespace hemuro::runtime {

struct WorkProblem {
  config::ConfigError error;  // the entry, the place and, for an unreachable one, every robot tried and why it cannot
  planning::Position at;      // the place [m]
};

// Every problem found, in the scenario's order (robots, stations, missions).
std::vector<WorkProblem> check_work(const PreparedRun& run);

// Whether the run's ground robots plan on the occupancy grid: the Bullet backend, or the ros backend's model of
// an SDF world (else they drive straight lines).
bool plans_on_the_grid(const PreparedRun& run);

} // namespace hemuro::runtime
