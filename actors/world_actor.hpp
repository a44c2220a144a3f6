#pragma once
// World actor: the run's physics as a service (protocols/world.hpp).
//   receives: Attach, PlanLegs, MoveCommand, StopMotion; its own step timer
//   replies:  AttachAck, LegPlans, MotionDone (when the motion ends)
//   sends:    MotionUpdate to each attached robot every status period while it moves or flies, and at
//             each motion's end
//   owns:     the physics::World (mutable run state over a shared static world); steps it at the
//             control rate in simulated time while any motion is active or any robot is airborne,
//             and not at all otherwise
//   supervised by: the runtime (a service)

#include "actors/actor_base.hpp"

#include <memory>

namespace hemuro::physics {
class World;
}

namespace hemuro::actors {

struct WorldActorConfig {
  std::shared_ptr<physics::World> world; // robots already added; named as the scenario names them
  double control_rate = 20.0;            // [Hz]
  double status_period = 1.0;            // [s] between MotionUpdates of a moving robot
};

proto::WorldService spawn_world_actor(caf::actor_system& sys, Environment env, WorldActorConfig config);

} // namespace hemuro::actors
