#pragma once
// Logging (thesis 4.1.7.1 and 4.2.1). Agents never print: they send LogLine
// to the logger, which stamps the simulated arrival time and writes
// `[12.3456 s][Agent] text` to events.log and `[Agent] text` to the terminal.
// Mission owners report every mission transition (MissionEvent) and battery
// managers every charging step (ChargingEvent); the logger keeps the mission
// log (missions.csv) and the run's counters from them.
//
//   any agent        --LogLine-------> logger
//   mission owner    --MissionEvent--> logger
//   battery manager  --ChargingEvent-> logger
// One-way only: nobody waits for the logger.

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

struct LogLine {
  std::string agent;
  std::string text;
};

enum class MissionEventKind : std::uint8_t {
  offered,     // announced to the robots (every auction)
  allocated,   // a robot confirmed the award
  started,     // the owner sent start
  completed,   // InformDone
  reallocated, // the executor failed or vanished: offered again (reason)
  failed       // given up: too many reallocations or past its absolute expiry (reason)
};

struct MissionEvent {
  std::string mission;
  MissionEventKind kind = MissionEventKind::offered;
  std::uint32_t auction = 0;
  std::string task;
  std::string owner;
  std::string executor;        // "" before allocation
  double deadline = 0.0;       // [s] relative
  double estimated = 0.0;      // [s] the executor's estimate (allocated)
  double execution_time = 0.0; // [s] reported by the executor (completed)
  FailureReason reason = FailureReason::failure; // reallocated, failed
  std::string detail;
};

enum class ChargingEventKind : std::uint8_t {
  requested,  // a charging auction started
  no_offer,   // no station offered a spot (the robot asks again later)
  granted,    // a spot was reserved
  arrived,    // docked at the spot
  completed,  // full
  aborted     // given up (reason in detail)
};

struct ChargingEvent {
  std::string robot;
  ChargingEventKind kind = ChargingEventKind::requested;
  std::string request;
  std::string spot;            // "Station/Spot" once granted
  double battery = 0.0;        // [%]
  std::string detail;
};

using Logger = caf::typed_actor<caf::reacts_to<LogLine>, caf::reacts_to<MissionEvent>, caf::reacts_to<ChargingEvent>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, LogLine& x) {
  return f(caf::meta::type_name("LogLine"), x.agent, x.text);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionEvent& x) {
  return f(caf::meta::type_name("MissionEvent"), x.mission, x.kind, x.auction, x.task, x.owner, x.executor, x.deadline,
           x.estimated, x.execution_time, x.reason, x.detail);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ChargingEvent& x) {
  return f(caf::meta::type_name("ChargingEvent"), x.robot, x.kind, x.request, x.spot, x.battery, x.detail);
}

} // namespace hemuro::proto
