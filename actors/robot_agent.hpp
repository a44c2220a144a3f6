#pragma once
// Robot agent: one per robot. Its handle (proto::RobotPublic) is the robot's
// public face for every conversation (Contract-Net participant, task module,
// charging client, motion subscriber); behind it run the modules it supervises.
//   receives: CallForProposals, AcceptProposal, RejectProposal, StartMission, CancelMission, AddTask,
//             AddEmergency, Charge* (from stations and spots), MotionUpdate (from the world);
//             ExecutionProgress, ExecutionEnded, ConsumeEnergy, BatteryLevel, ChargeNeeded,
//             ChargeFinished (from its modules); its reservation timer; InjectFault (protocols/faults.hpp)
//   sends:    Proposal, Refusal, Confirm, InformDone, Failure (to owners); work to its modules
//   owns:     the robot's snapshot (status, pose, battery) and its jobs: the reserved mission, the
//             running job (a mission or its charging sequence) and the one queued behind it
//   supervises: bidder, executor, battery manager, status reporter (linked; restarted when they crash,
//             at most `max_restarts` per module within `restart_window`, then the agent fails)
//   supervised by: the fleet supervisor

#include "actors/robot_modules.hpp"
#include "protocols/robot.hpp"

namespace hemuro::actors {

struct RobotAgentConfig {
  RobotIdentity robot;
  proto::RobotSnapshot initial;      // name, model, category, pose, battery
  planning::BidParams bid;
  double bid_latency_min = 0.0;      // [s] proposals leave after uniform[min, max]
  double bid_latency_max = 0.0;
  double bid_window = 5.0;           // [s] used to bound the bidder
  double award_window = 2.0;         // [s] the reservation lapses after twice this without StartMission
  planning::BatteryRule battery_rule;
  double battery_check_period = 5.0; // [s]
  double charge_bid_window = 5.0;    // [s]
  double charge_award_window = 2.0;  // [s]
  double status_period = 1.0;        // [s]
  double speed_noise = 0.0;
  double duration_noise = 0.0;
  int max_restarts = 5;              // per module within restart_window
  double restart_window = 60.0;      // [s]
};

proto::RobotPublic spawn_robot_agent(caf::actor_system& sys, Environment env, RobotAgentConfig config);

} // namespace hemuro::actors
