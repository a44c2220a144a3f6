#pragma once
// The physics world as a service: one actor owns the run's physics::World,
// steps it at the control rate in simulated time while anything moves, and
// answers robots' modules.
//
//   agent    --Attach(robot, subscriber)--> world    reply AttachAck with the current pose
//   world    --MotionUpdate----------------> agent   every status period while moving, and at each motion's end
//   module   --PlanLegs(robot, legs)-------> world    reply LegPlans: planned path lengths
//   executor --MoveCommand-----------------> world    reply MotionDone when the motion ends (ok | failure)
//   executor --StopMotion------------------> world    the pending MoveCommand ends with "stopped"
//   executor --DrainBattery----------------> world    a step's fixed cost (and fault injection: a sudden loss)
//   spot     --ChargeBattery---------------> world    reply BatteryReading: energy delivered at a charging spot
//   faults   --StallRobot------------------> world    the robot's body cannot move for a while
// The world holds each robot's battery, as it holds its pose: the physical
// truth that a restarted agent reads back (AttachAck), and that drains by the
// robot model's battery spec while the robot moves.
// The requester bounds every request with a timeout (a MoveCommand's own
// timeout plus a margin), so a lost world never blocks a robot forever.

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

enum class MoveKind : std::uint8_t {
  navigate,  // ground robot: plan and follow a path (goTo, moveBaseGoal)
  fly_to,    // airborne: straight line, climbing over obstacles
  take_off,  // climb to target.z above the floor
  land       // descend to the surface below
};

struct MotionUpdate {
  std::string robot_name;
  Position position;       // world frame [m]
  double yaw = 0.0;        // [rad]
  bool airborne = false;
  double odometer = 0.0;   // [m] driven or flown since spawn
  double airborne_time = 0.0; // [s] spent airborne since spawn
  double driving_distance = 0.0; // [m] driven on the ground since spawn
  double driving_time = 0.0;  // [s] spent moving on the ground since spawn
  double battery = 100.0;  // [%]
  double time = 0.0;       // [s] simulated
};

using MotionSubscriber = caf::typed_actor<caf::reacts_to<MotionUpdate>>;

struct Attach {
  std::string robot_name;
  MotionSubscriber subscriber;
};

struct AttachAck {
  bool ok = false;
  std::string reason;      // when !ok: "no robot named ..."
  MotionUpdate state;
};

struct LegQuery {
  Position from;
  Position to;
  bool airborne = false;
};

struct LegPlan {
  bool reachable = false;
  double length = 0.0;     // [m] along the planned path
  std::string reason;
};

struct PlanLegs {
  std::string robot_name;
  std::vector<LegQuery> legs;
};

struct LegPlans {
  std::vector<LegPlan> legs;  // one per query, same order
};

struct MoveCommand {
  std::string robot_name;
  MoveKind kind = MoveKind::navigate;
  Position target;
  double speed_scale = 1.0;   // execution noise: a factor on the model's speed
  double timeout = 600.0;     // [s] simulated; the motion fails with "timeout" past it
};

struct MotionDone {
  std::string robot_name;
  bool ok = false;
  std::string failure;        // "unreachable: ...", "stuck: ...", "timeout", "stopped", "replaced"
  double distance = 0.0;      // [m]
  double duration = 0.0;      // [s]
  Position position;          // where the robot ended
};

struct StopMotion {
  std::string robot_name;
};

struct DrainBattery {
  std::string robot_name;
  double amount = 0.0;        // [battery %]
  std::string what;           // the step or fault, for the log
};

struct ChargeBattery {
  std::string robot_name;
  double amount = 0.0;        // [battery %] offered
};

struct BatteryReading {
  std::string robot_name;
  double level = 0.0;         // [%] after the charge
  double added = 0.0;         // [%] what fitted
  Position position;          // where the robot is (a spot charges only what stands on it)
};

struct StallRobot {
  std::string robot_name;
  double duration = 0.0;      // [s]
};

using WorldService =
  caf::typed_actor<caf::replies_to<Attach>::with<AttachAck>, caf::replies_to<PlanLegs>::with<LegPlans>,
                   caf::replies_to<MoveCommand>::with<MotionDone>, caf::reacts_to<StopMotion>,
                   caf::reacts_to<DrainBattery>, caf::replies_to<ChargeBattery>::with<BatteryReading>,
                   caf::reacts_to<StallRobot>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MotionUpdate& x) {
  return f(caf::meta::type_name("MotionUpdate"), x.robot_name, x.position, x.yaw, x.airborne, x.odometer,
           x.airborne_time, x.driving_distance, x.driving_time, x.battery, x.time);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Attach& x) {
  return f(caf::meta::type_name("Attach"), x.robot_name, x.subscriber);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AttachAck& x) {
  return f(caf::meta::type_name("AttachAck"), x.ok, x.reason, x.state);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LegQuery& x) {
  return f(caf::meta::type_name("LegQuery"), x.from, x.to, x.airborne);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LegPlan& x) {
  return f(caf::meta::type_name("LegPlan"), x.reachable, x.length, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, PlanLegs& x) {
  return f(caf::meta::type_name("PlanLegs"), x.robot_name, x.legs);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LegPlans& x) {
  return f(caf::meta::type_name("LegPlans"), x.legs);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MoveCommand& x) {
  return f(caf::meta::type_name("MoveCommand"), x.robot_name, x.kind, x.target, x.speed_scale, x.timeout);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MotionDone& x) {
  return f(caf::meta::type_name("MotionDone"), x.robot_name, x.ok, x.failure, x.distance, x.duration, x.position);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StopMotion& x) {
  return f(caf::meta::type_name("StopMotion"), x.robot_name);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, DrainBattery& x) {
  return f(caf::meta::type_name("DrainBattery"), x.robot_name, x.amount, x.what);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeBattery& x) {
  return f(caf::meta::type_name("ChargeBattery"), x.robot_name, x.amount);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, BatteryReading& x) {
  return f(caf::meta::type_name("BatteryReading"), x.robot_name, x.level, x.added, x.position);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StallRobot& x) {
  return f(caf::meta::type_name("StallRobot"), x.robot_name, x.duration);
}

} // namespace hemuro::proto
