#include "actors/recorder.hpp"

#include "history/jsonl.hpp"

#include <set>

namespace hemuro::actors {

namespace {

bool is_end(history::Kind k) {
  return k == history::Kind::mission_completed || k == history::Kind::mission_failed ||
         k == history::Kind::mission_cancelled;
}

class RecorderActor : public ActorBase<proto::Recorder> {
public:
  RecorderActor(caf::actor_config& cfg, Environment env, std::shared_ptr<RunProgress> progress,
                std::shared_ptr<history::LiveFeed> feed, RecorderStart start)
    : ActorBase(cfg, std::move(env), ActorKind::recorder, "Recorder"), progress_(std::move(progress)),
      feed_(std::move(feed)), stream_(std::move(start.stream)) {
    for (auto& e : start.earlier) keep(std::move(e));
  }

  behavior_type make_behavior() override {
    return {
      [this](proto::Trace& t) {
        if (t.again && holds(t.event)) return;
        if (stream_) stream_->write(history::to_json_line(t.event) + "\n");
        keep(std::move(t.event));
      },
      [this](const proto::GetHistory&) { return history_; },
    };
  }

private:
  void keep(history::Event e) {
    if (e.kind == history::Kind::mission_submitted && booked_.insert(e.mission).second)
      progress_->booked.store(booked_.size(), std::memory_order_release);
    if (is_end(e.kind) && ended_.insert(e.mission).second)
      progress_->ended.store(ended_.size(), std::memory_order_release);
    progress_->sim_time.store(e.time, std::memory_order_relaxed);
    if (e.kind == history::Kind::actor_down && e.name == "scenario") progress_->gave_up.store(true);
    if (feed_) feed_->publish(history_.size(), e);
    history_.push_back(std::move(e));
  }

  // Whether the history already holds what an event traced again stands for (only submissions and
  // ends are traced again: anything else counts as held).
  bool holds(const history::Event& e) const {
    if (e.kind == history::Kind::mission_submitted) return booked_.count(e.mission) > 0;
    if (is_end(e.kind)) return ended_.count(e.mission) > 0;
    return true;
  }

  std::shared_ptr<RunProgress> progress_;
  std::shared_ptr<history::LiveFeed> feed_;
  std::shared_ptr<storage::AppendFile> stream_;
  history::History history_;
  std::set<std::string> booked_;
  std::set<std::string> ended_;
};

} // namespace

proto::Recorder spawn_recorder(caf::actor_system& sys, Environment env, std::shared_ptr<RunProgress> progress,
                               std::shared_ptr<history::LiveFeed> feed, RecorderStart start) {
  return spawn_counted<RecorderActor>(sys, std::move(env), std::move(progress), std::move(feed), std::move(start));
}

} // namespace hemuro::actors
