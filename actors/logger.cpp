#include "actors/logger.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace hemuro::actors {

namespace {

class LoggerActor : public ActorBase<proto::Logger> {
public:
  LoggerActor(caf::actor_config& cfg, Environment env, LoggerSinks sinks, std::shared_ptr<RunRecord> record)
    : ActorBase(cfg, std::move(env), ActorKind::logger, "Logger"), sinks_(std::move(sinks)),
      record_(std::move(record)) {}

  behavior_type make_behavior() override {
    return {
      [this](const proto::LogLine& line) { write(line.agent, line.text); },
      [this](const proto::MissionEvent& e) { on_mission(e); },
      [this](const proto::ChargingEvent& e) { on_charging(e); },
    };
  }

private:
  void write(const std::string& agent, const std::string& text) {
    const double t = now();
    if (sinks_.events) sinks_.events->info("[{:.4f} s][{}] {}", t, agent, text);
    if (sinks_.terminal) sinks_.terminal->info("[{}] {}", agent, text);
    std::lock_guard lock{record_->mutex};
    ++record_->log_lines;
    record_->sim_time = t;
  }

  void on_mission(const proto::MissionEvent& e) {
    const double t = now();
    {
      std::lock_guard lock{record_->mutex};
      record_->sim_time = t;
      MissionRow& row = record_->missions[e.mission];
      row.id = e.mission;
      row.task = e.task;
      row.owner = e.owner;
      row.deadline = e.deadline;
      using K = proto::MissionEventKind;
      switch (e.kind) {
        case K::offered:
          if (row.offered < 0) row.offered = t;
          if (record_->first_offer < 0) record_->first_offer = t;
          row.auctions = std::max(row.auctions, e.auction);
          row.status = "Allocating";
          break;
        case K::allocated:
          row.allocated = t;
          row.executor = e.executor;
          row.estimated = e.estimated;
          break;
        case K::started:
          row.started = t;
          row.status = "Executing";
          break;
        case K::completed:
          row.finished = t;
          row.actual = e.execution_time;
          row.status = "Complete";
          ++record_->completed;
          record_->last_terminal = t;
          break;
        case K::reallocated: {
          const std::string reason{proto::to_string(e.reason)};
          ++row.reallocations;
          row.reasons.push_back(reason);
          ++record_->reallocations_by_reason[reason];
          row.status = "Allocating";
          break;
        }
        case K::failed:
          row.finished = t;
          row.status = "Failed";
          row.reasons.push_back("gave_up:" + std::string{proto::to_string(e.reason)});
          ++record_->failed;
          record_->last_terminal = t;
          break;
      }
    }
    record_->changed.notify_all();
  }

  void on_charging(const proto::ChargingEvent& e) {
    std::lock_guard lock{record_->mutex};
    record_->sim_time = now();
    using K = proto::ChargingEventKind;
    switch (e.kind) {
      case K::requested: ++record_->charging_requests; break;
      case K::no_offer: ++record_->charging_no_offer; break;
      case K::granted: ++record_->charging_granted; break;
      case K::arrived: break;
      case K::completed: ++record_->charging_completed; break;
      case K::aborted: ++record_->charging_aborted; break;
    }
  }

  LoggerSinks sinks_;
  std::shared_ptr<RunRecord> record_;
};

} // namespace

proto::Logger spawn_logger(caf::actor_system& sys, Environment env, LoggerSinks sinks,
                           std::shared_ptr<RunRecord> record) {
  return spawn_counted<LoggerActor>(sys, std::move(env), std::move(sinks), std::move(record));
}

} // namespace hemuro::actors
