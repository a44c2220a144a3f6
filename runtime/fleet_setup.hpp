#pragma once
// Scenario -> actor configurations: the stations, robot agents and mission
// owners of the supervision tree, and the physics world they move in.

#include "actors/scenario_tree.hpp"
#include "actors/world_actor.hpp"
#include "physics/world.hpp"
#include "runtime/prepared_run.hpp"

namespace hemuro::runtime {

// The tree's agents and its restart intensities (the services' fronts and sinks are the run's to add).
// `expires_after` [s], when > 0, is the absolute deadline of missions the scenario leaves without one.
actors::ScenarioTree make_scenario_tree(const PreparedRun& run, double expires_after = 0.0);

// The physics world of a run (kinematic or Bullet), its robots at their start poses.
std::shared_ptr<physics::World> make_physics_world(const PreparedRun& run);
// Adds the scenario's robots to `world` at their start poses.
void add_robots(const PreparedRun& run, physics::World& world);

// Every robot's battery as the world holds it, at its start level, in the world's robot order.
std::vector<actors::RobotBattery> robot_batteries(const PreparedRun& run);

} // namespace hemuro::runtime
