#pragma once
// Scenario -> actor configurations: the stations, robot agents and mission
// owners that the fleet supervisor spawns.

#include "actors/fleet_supervisor.hpp"
#include "physics/world.hpp"
#include "runtime/prepared_run.hpp"

namespace hemuro::runtime {

actors::FleetConfig make_fleet_config(const PreparedRun& run);

// The physics world of a run, its robots at their start poses.
std::shared_ptr<physics::World> make_physics_world(const PreparedRun& run);

} // namespace hemuro::runtime
