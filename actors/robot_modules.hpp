#pragma once
// The modules of a robot agent (protocols/robot_modules.hpp), each an actor
// the agent spawns, links and restarts.
//
// Bidder          receives EstimateOffer; replies BidEstimate. Decomposes the task (Algorithm 1),
//                 asks the world for the planned length of every leg, estimates energy and time,
//                 applies the bid rules. Stateless.
// Executor        receives ExecuteMission, AbortExecution, ChargingDone; its step and deadline timers.
//                 Runs the atomic steps one by one (motion through the world, timed steps on its
//                 timers, the charge step by waiting for ChargingDone), enforces the relative deadline,
//                 reports ExecutionProgress and ExecutionEnded to the agent, and each step's fixed
//                 cost to the world (DrainBattery); traces each step.
// BatteryManager  receives MotionUpdate (the level, as the world holds it), MissionEnergy, Docked,
//                 CancelCharge and the charging client's messages; its check timer and charging timers.
//                 Checks the battery rule every check period (the first one at a seeded offset) and at
//                 once when the level crosses the low threshold; runs the charging auction
//                 (planning::ChargingSession); reports BatteryLevel, ChargeNeeded, ChargeFinished to the
//                 agent. A reservation lapses when the robot has not docked by its end, a docked session
//                 when it lasts twice the time to fill up plus a minute.
// StatusReporter  receives RobotSnapshot; sends AgentStatus to the directory every status period.

#include "actors/actor_base.hpp"
#include "planning/bid_rules.hpp"
#include "planning/battery_rule.hpp"
#include "planning/path_oracle.hpp"
#include "planning/robot_model.hpp"
#include "protocols/directory.hpp"
#include "protocols/robot_modules.hpp"

#include <memory>

namespace hemuro::actors {

// What every module of one robot knows about it.
struct RobotIdentity {
  std::string name;
  std::shared_ptr<const planning::RobotModel> model;
  planning::Position base;       // where goToBasis returns
  std::shared_ptr<const planning::PathOracle> oracle;  // leg lengths without asking the world; null: ask it
};

struct BidderConfig {
  RobotIdentity robot;
  planning::BidParams params;
  double world_timeout = 2.0;    // [s] bound on the leg-length query
};

struct ExecutorConfig {
  RobotIdentity robot;
  proto::ModuleHost host;
  double speed_noise = 0.0;      // speed factor uniform in [1 - n, 1 + n]
  double duration_noise = 0.0;   // timed steps last duration * uniform[1 - n, 1 + n]
  double charge_timeout = 600.0; // [s] bound on waiting at a spot
};

struct BatteryConfig {
  RobotIdentity robot;
  proto::ModuleHost host;
  proto::ChargingClient client;  // the agent's handle, where stations answer
  double initial_level = 100.0;  // [%]
  planning::BatteryRule rule;
  double check_period = 5.0;     // [s]
  double bid_window = 5.0;       // [s] charging auction
  double award_window = 2.0;     // [s]
  bool close_when_answered = false;  // the bids close once every station asked has answered
};

struct ReporterConfig {
  proto::RobotSnapshot initial;
  proto::RobotEntry entry;       // the agent, as the directory lists it
  double period = 1.0;           // [s]
};

proto::BidderModule spawn_bidder(caf::actor_system& sys, Environment env, BidderConfig config);
proto::ExecutorModule spawn_executor(caf::actor_system& sys, Environment env, ExecutorConfig config);
proto::BatteryModule spawn_battery_manager(caf::actor_system& sys, Environment env, BatteryConfig config);
proto::StatusReporterModule spawn_status_reporter(caf::actor_system& sys, Environment env, ReporterConfig config);

} // namespace hemuro::actors
