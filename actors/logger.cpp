#include "actors/logger.hpp"

#include <spdlog/spdlog.h>

namespace hemuro::actors {

namespace {

using LoggerIface = proto::Logger::extend_with<proto::FaultTarget>;

class LoggerActor : public ActorBase<LoggerIface> {
public:
  LoggerActor(caf::actor_config& cfg, Environment env, LoggerSinks sinks)
    : ActorBase(cfg, std::move(env), ActorKind::logger, "Logger"), sinks_(std::move(sinks)) {}

  behavior_type make_behavior() override {
    return {
      [](const proto::InjectFault& f) { crash(f); },
      [this](const proto::LogLine& line) { write(line.agent, line.text); },
    };
  }

private:
  void write(const std::string& agent, const std::string& text) {
    const double t = now();
    if (sinks_.events) sinks_.events->info("[{:.4f} s][{}] {}", t, agent, text);
    if (sinks_.terminal) sinks_.terminal->info("[{:.4f} s][{}] {}", t, agent, text);
  }

  LoggerSinks sinks_;
};

} // namespace

proto::Logger spawn_logger(caf::actor_system& sys, Environment env, LoggerSinks sinks) {
  return caf::actor_cast<proto::Logger>(spawn_counted<LoggerActor>(sys, std::move(env), std::move(sinks)));
}

} // namespace hemuro::actors
