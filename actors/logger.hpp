#pragma once
// Logger actor (thesis 4.2.1).
//   receives: LogLine, MissionEvent, ChargingEvent (protocols/logging.hpp)
//   replies:  nothing; nobody waits for it
//   owns:     the event log sink (events.log), the terminal sink, the RunRecord
//   supervised by: the runtime (it is a service, spawned first, stopped last)

#include "actors/actor_base.hpp"
#include "actors/run_record.hpp"

#include <memory>

namespace spdlog {
class logger;
}

namespace hemuro::actors {

struct LoggerSinks {
  std::shared_ptr<spdlog::logger> events;    // `[12.3456 s][Agent] text`; null: none
  std::shared_ptr<spdlog::logger> terminal;  // `[Agent] text`; null: quiet
};

proto::Logger spawn_logger(caf::actor_system& sys, Environment env,
                                                            LoggerSinks sinks, std::shared_ptr<RunRecord> record);

} // namespace hemuro::actors
