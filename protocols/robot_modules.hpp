#pragma once
// Inside one robot: the agent (the robot's public face, its blackboard and
// the supervisor of its modules) and the modules it runs as actors.
//
//   agent    --EstimateOffer(offer, snapshot)--> bidder     reply BidEstimate (bounded request), only for
//                                                            legs the robot's path oracle cannot price
//                                                            (the agent prices the others itself)
//   agent    --ExecuteMission------------------> executor
//   executor --ExecutionProgress---------------> agent      at each step: remaining energy estimate
//   executor --DrainBattery--------------------> world      fixed cost of a step (protocols/world.hpp)
//   executor --ExecutionEnded------------------> agent      ok, or failure with a reason
//   agent    --AbortExecution------------------> executor   stops motion; ExecutionEnded follows
//   agent    --ChargingDone--------------------> executor   the spot reported the end of charging
//   agent    --MotionUpdate, Charge*-----------> battery    forwarded from the world and the stations
//   agent    --MissionEnergy-------------------> battery    what the running mission still needs; or, idle,
//                                                            the work it declined for its battery (the
//                                                            battery then charges between missions)
//   agent    --Docked--------------------------> battery    the executor reached the reserved spot: start charging
//   agent    --CancelCharge--------------------> battery    the charging sequence ended early: free the spot
//   battery  --BatteryLevel--------------------> agent      after every change; charge_pending turning true
//                                                            makes the agent redirect its running mission
//   battery  --ChargeNeeded(reservation)-------> agent      a spot is reserved: redirect and go charging
//   battery  --ChargeFinished------------------> agent      charging ended (full, or aborted)
//   agent    --RobotSnapshot-------------------> reporter   on change; the reporter tells the directory every period
// The agent holds the only copy of the robot's status, so that locking on an
// award is one decision in one actor. A module that crashes is restarted by
// the agent from the snapshot (the battery level survives; a running mission
// is reported to its owner as Failure(failure) and re-auctioned).

#include "protocols/charging.hpp"
#include "protocols/contract_net.hpp"
#include "protocols/faults.hpp"
#include "protocols/world.hpp"

#include "planning/refusal.hpp"

namespace hemuro::proto {

struct RobotSnapshot {
  std::string name;
  std::string model;
  Category category = Category::ugv;
  RobotStatus status = RobotStatus::available;
  Position position;
  double yaw = 0.0;
  bool airborne = false;
  double battery = 100.0;      // [%]
  std::string mission;         // running or reserved mission, "" when none
  bool charge_pending = false; // a charging auction runs: no new bids
  double time = 0.0;           // [s] simulated, of the last change
  bool accepting = true;       // it takes new work now, or into its queue
  double free_at = 0.0;        // [s] simulated: when it expects to have done the missions it holds
};

struct EstimateOffer {
  MissionOffer offer;
  RobotSnapshot robot;
};

struct BidEstimate {
  std::string mission;
  bool propose = false;
  std::string refusal;
  double price = 0.0;
  double energy = 0.0;         // [battery %]
  double duration = 0.0;       // [s]
  Position end;                // [m] where the plan leaves the robot
  double short_of_battery = 0.0;  // [battery %] refused for the battery: what the offer needs; else 0
  planning::RefusalKind kind = planning::RefusalKind::other;  // why not, as a kind
};

struct ExecuteMission {
  MissionOffer offer;
  std::uint32_t auction = 0;
  RobotSnapshot robot;
  bool charging = false;       // the robot's own charging sequence (lowBattery)
  ChargeAccept reservation;    // charging only: the spot to dock at
};

struct ExecutionProgress {
  std::string mission;
  std::uint32_t step = 0;      // 0-based index of the step starting now
  std::uint32_t steps = 0;
  std::string step_name;
  double remaining_energy = 0.0; // [battery %] estimate from this step on
  bool docking = false;        // the step is chargeBattery: the robot is at its spot
};

struct ExecutionEnded {
  std::string mission;
  std::uint32_t auction = 0;
  bool ok = false;
  FailureReason reason = FailureReason::failure;
  std::string detail;
  double execution_time = 0.0; // [s]
  bool airborne = false;       // where the run left the robot (a UAV: in the air, or landed)
};

struct AbortExecution {
  std::string mission;
  FailureReason reason = FailureReason::cancelled;
  std::string detail;
};

struct ChargingDone {
  std::string request;
  bool full = false;
  std::string reason;
};

struct MissionEnergy {
  double remaining = 0.0;      // [battery %]
  // [battery %] calibrated estimates: the least work an idle robot declined because it would have
  // ended at or below the low threshold, and it bid for nothing else meanwhile; 0: none.
  double wanted = 0.0;
};

struct BatteryLevel {
  double level = 0.0;          // [%]
  bool charge_pending = false; // a charging auction or reservation is under way
};

struct Docked {
  std::string request;
};

struct CancelCharge {
  std::string request;
  std::string reason;
};

struct ChargeNeeded {
  ChargeAccept reservation;
  double battery = 0.0;        // [%]
  std::string reason;          // "low" or "cannot_finish"
};

struct ChargeFinished {
  std::string request;
  bool full = false;
  double battery = 0.0;
};

// Every module also takes InjectFault (protocols/faults.hpp), on which it crashes.
using BidderModule = caf::typed_actor<caf::replies_to<EstimateOffer>::with<BidEstimate>>::extend_with<FaultTarget>;

using ExecutorModule = caf::typed_actor<caf::reacts_to<ExecuteMission>, caf::reacts_to<AbortExecution>,
                                        caf::reacts_to<ChargingDone>>::extend_with<FaultTarget>;

using BatteryModule =
  caf::typed_actor<caf::reacts_to<MotionUpdate>, caf::reacts_to<MissionEnergy>,
                   caf::reacts_to<Docked>, caf::reacts_to<CancelCharge>>::extend_with<ChargingClient, FaultTarget>;

using StatusReporterModule = caf::typed_actor<caf::reacts_to<RobotSnapshot>>::extend_with<FaultTarget>;

// The agent as its modules see it.
using ModuleHost =
  caf::typed_actor<caf::reacts_to<ExecutionProgress>, caf::reacts_to<ExecutionEnded>,
                   caf::reacts_to<BatteryLevel>, caf::reacts_to<ChargeNeeded>, caf::reacts_to<ChargeFinished>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RobotSnapshot& x) {
  return f(caf::meta::type_name("RobotSnapshot"), x.name, x.model, x.category, x.status, x.position, x.yaw,
           x.airborne, x.battery, x.mission, x.charge_pending, x.time);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, EstimateOffer& x) {
  return f(caf::meta::type_name("EstimateOffer"), x.offer, x.robot);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, BidEstimate& x) {
  return f(caf::meta::type_name("BidEstimate"), x.mission, x.propose, x.refusal, x.price, x.energy, x.duration, x.end,
           x.short_of_battery, x.kind);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ExecuteMission& x) {
  return f(caf::meta::type_name("ExecuteMission"), x.offer, x.auction, x.robot, x.charging, x.reservation);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ExecutionProgress& x) {
  return f(caf::meta::type_name("ExecutionProgress"), x.mission, x.step, x.steps, x.step_name, x.remaining_energy,
           x.docking);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ExecutionEnded& x) {
  return f(caf::meta::type_name("ExecutionEnded"), x.mission, x.auction, x.ok, x.reason, x.detail, x.execution_time,
           x.airborne);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AbortExecution& x) {
  return f(caf::meta::type_name("AbortExecution"), x.mission, x.reason, x.detail);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargingDone& x) {
  return f(caf::meta::type_name("ChargingDone"), x.request, x.full, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionEnergy& x) {
  return f(caf::meta::type_name("MissionEnergy"), x.remaining, x.wanted);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, BatteryLevel& x) {
  return f(caf::meta::type_name("BatteryLevel"), x.level, x.charge_pending);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Docked& x) {
  return f(caf::meta::type_name("Docked"), x.request);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CancelCharge& x) {
  return f(caf::meta::type_name("CancelCharge"), x.request, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeNeeded& x) {
  return f(caf::meta::type_name("ChargeNeeded"), x.reservation, x.battery, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargeFinished& x) {
  return f(caf::meta::type_name("ChargeFinished"), x.request, x.full, x.battery);
}

} // namespace hemuro::proto
