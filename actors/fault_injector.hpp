#pragma once
// Fault injector: carries out a run's fault schedule at its simulated times.
//   sends:    InjectFault (crash, kill, mute) to the scenario supervisor, which routes it by name;
//             StallRobot, DrainBattery to the world; a trace of every fault it injects
//   owns:     the schedule; a timer per fault
//   supervised by: the runtime (instrumentation, like the recorder)

#include "actors/actor_base.hpp"
#include "actors/supervisor.hpp"

#include <vector>

namespace hemuro::actors {

struct PlannedFault {
  enum class Kind : std::uint8_t { crash, kill, mute, stall, drain };
  Kind kind = Kind::crash;
  std::string target;
  double at = 0.0;        // [s]
  double duration = 0.0;  // [s] mute, stall
  double amount = 0.0;    // [%] drain
  std::string text;       // as written, for the log
};

caf::actor spawn_fault_injector(caf::actor_system& sys, Environment env, Supervisor root,
                                std::vector<PlannedFault> faults);

} // namespace hemuro::actors
