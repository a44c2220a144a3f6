#pragma once
// Robot agent: one per robot. Its handle (proto::RobotPublic) is the robot's
// public face for every conversation (Contract-Net participant, task module,
// charging client, motion subscriber, fault target); behind it run the modules
// it supervises.
//   receives: CallForProposals, AcceptProposal, RejectProposal, StartMission, CancelMission, OutcomeAck,
//             QueryMission, AddTask, AddEmergency, Charge* (from stations and spots), MotionUpdate (from
//             the world); ExecutionProgress, ExecutionEnded, BatteryLevel, ChargeNeeded, ChargeFinished
//             (from its modules); its reservation and report timers; InjectFault (protocols/faults.hpp)
//   sends:    Proposal, Refusal, Confirm, InformDone, Failure, MissionState (to owners); work to its
//             modules; traces of its work to the recorder
//   owns:     the robot's snapshot (status, pose, battery as the world reports it) and its jobs: the
//             reserved mission, the running job (a mission or its charging sequence), the one queued
//             behind it, and every outcome its owner has not acknowledged yet (reported again every
//             report period, to the owner's latest handle, until it is). What it runs and what it
//             reports is journaled: a restarted agent reports a mission it lost as failed(restarted) and
//             repeats the outcomes still unacknowledged.
//   supervises: bidder, executor, battery manager, status reporter (linked, one for one: restarted when
//             they crash, at most `max_restarts` each within `restart_window`, then the agent fails)
//   supervised by: the fleet supervisor

#include "actors/robot_modules.hpp"
#include "protocols/robot.hpp"

namespace hemuro::actors {

struct RobotAgentConfig {
  RobotIdentity robot;
  proto::RobotSnapshot initial;      // name, model, category, pose, battery
  planning::BidParams bid;
  std::vector<planning::Goal> landing_places;  // UAVs: its base and the spots that charge it
  double bid_latency_min = 0.0;      // [s] proposals leave after uniform[min, max]
  double bid_latency_max = 0.0;
  double bid_window = 5.0;           // [s] used to bound the bidder
  // [s] how long an idle robot short of battery for the work it declined waits for a call it can take
  // before it charges (calibrated estimates): a bid window, or the owners' re-offer interval when their
  // rounds close once answered (they call again that soon)
  double shortage_wait = 5.0;
  int queue = 1;                     // missions it may hold (running, reserved, queued); 1 = the thesis's rule
  double award_window = 2.0;         // [s] the reservation lapses after twice this without StartMission
  planning::BatteryRule battery_rule;
  double battery_check_period = 5.0; // [s]
  double charge_bid_window = 5.0;    // [s]
  bool charge_close_when_answered = false;  // the charging auction closes once every station has answered
  double charge_award_window = 2.0;  // [s]
  double status_period = 1.0;        // [s]
  double speed_noise = 0.0;
  double duration_noise = 0.0;
  int max_restarts = 5;              // per module within restart_window
  double restart_window = 60.0;      // [s]
  double report_period = 3.0;        // [s] between reports of an unacknowledged outcome
  int max_reports = 200;             // then the outcome is given up (the owner's watchdog decides)
};

proto::RobotPublic spawn_robot_agent(caf::actor_system& sys, Environment env, RobotAgentConfig config);

} // namespace hemuro::actors
