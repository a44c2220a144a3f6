#pragma once
// Logger actor (thesis 4.2.1).
//   receives: LogLine (protocols/logging.hpp)
//   replies:  nothing; nobody waits for it
//   owns:     nothing but the sinks it writes to (events.log, the terminal), which outlive it: a
//             restarted logger goes on writing the same files
//   supervised by: the services supervisor, behind a stable front (actors/service_front.hpp)

#include "actors/actor_base.hpp"

#include <memory>

namespace spdlog {
class logger;
}

namespace hemuro::actors {

struct LoggerSinks {
  std::shared_ptr<spdlog::logger> events;    // `[12.3456 s][Agent] text`; null: none
  std::shared_ptr<spdlog::logger> terminal;  // the same lines, `[12.3456 s][Agent] text`; null: quiet
};

proto::Logger spawn_logger(caf::actor_system& sys, Environment env, LoggerSinks sinks);

} // namespace hemuro::actors
