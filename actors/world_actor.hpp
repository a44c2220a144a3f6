#pragma once
// World actor: the run's physics as a service (protocols/world.hpp).
//   receives: Attach, PlanLegs, MoveCommand, StopMotion, DrainBattery, ChargeBattery, StallRobot; its
//             step timer; down messages of its subscribers
//   replies:  AttachAck, LegPlans, MotionDone (when the motion ends), BatteryReading
//   sends:    MotionUpdate to each attached robot every status period while it moves or flies, at each
//             motion's end and at every battery change; robot samples to the recorder
//   owns:     the physics::World (mutable run state over a shared static world) and every robot's
//             battery (planning::BatteryPack): the physical truth a restarted agent reads back. Steps
//             the world at the control rate in simulated time while any motion is active or any robot
//             is airborne, and not at all otherwise; a live world (real robots: World::live) all the
//             time, its robots' battery readings (World::measured_battery) replacing the modelled
//             levels. A robot whose agent goes down stops where it is.
//   supervised by: the runtime (a service)

#include "actors/actor_base.hpp"
#include "planning/robot_model.hpp"

#include <memory>

namespace hemuro::physics {
class World;
}

namespace hemuro::actors {

struct RobotBattery {
  std::shared_ptr<const planning::RobotModel> model;  // its battery spec
  double level = 100.0;                               // [%] at the start
};

struct WorldActorConfig {
  std::shared_ptr<physics::World> world; // robots already added; named as the scenario names them
  double control_rate = 20.0;            // [Hz]
  double status_period = 1.0;            // [s] between MotionUpdates of a moving robot
  std::vector<RobotBattery> batteries;   // by robot index; empty entries drain nothing (a full pack)
};

proto::WorldService spawn_world_actor(caf::actor_system& sys, Environment env, WorldActorConfig config);

} // namespace hemuro::actors
