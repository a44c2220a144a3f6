#include "actors/recorder.hpp"

#include "history/jsonl.hpp"
#include "history/thinning.hpp"

#include <algorithm>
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
        if (stream_) stream_->write(history::to_json_line(t.event) + "\n");  // every event, before thinning
        keep(std::move(t.event));
      },
      [this](const proto::GetHistory&) {
        history::History out;
        out.reserve(history_.size() - gone_count_);
        for (std::size_t i = 0; i < history_.size(); ++i)
          if (!gone_[i]) out.push_back(history_[i]);
        return out;
      },
    };
  }

private:
  // Every event (a resumed run's earlier ones too) counts towards the run's progress, goes to the live
  // feed (with its sequence number) and into the history, which the thinning rule (history/thinning.hpp)
  // keeps bounded per mission: what it leaves out is emptied at once and compacted away now and then.
  void keep(history::Event e) {
    if (e.kind == history::Kind::mission_submitted && booked_.insert(e.mission).second)
      progress_->booked.store(booked_.size(), std::memory_order_release);
    if (is_end(e.kind) && ended_.insert(e.mission).second)
      progress_->ended.store(ended_.size(), std::memory_order_release);
    progress_->sim_time.store(e.time, std::memory_order_relaxed);
    if (e.kind == history::Kind::actor_down && e.name == "scenario") progress_->gave_up.store(true);
    const std::uint64_t seq = next_seq_++;
    if (feed_) feed_->publish(seq, e);
    history_.push_back(std::move(e));
    seqs_.push_back(seq);
    gone_.push_back(false);
    drops_.clear();
    thinner_.take(history_.back(), seq, drops_);
    for (const auto s : drops_) {
      const auto it = std::lower_bound(seqs_.begin(), seqs_.end(), s);
      if (it == seqs_.end() || *it != s) continue;
      const auto i = static_cast<std::size_t>(it - seqs_.begin());
      if (gone_[i]) continue;
      gone_[i] = true;
      history_[i] = history::Event{};  // frees what it held
      ++gone_count_;
    }
    if (gone_count_ > 65536 && 2 * gone_count_ > history_.size()) compact();
  }

  void compact() {
    std::size_t to = 0;
    for (std::size_t i = 0; i < history_.size(); ++i) {
      if (gone_[i]) continue;
      if (to != i) {
        history_[to] = std::move(history_[i]);
        seqs_[to] = seqs_[i];
      }
      ++to;
    }
    history_.resize(to);
    seqs_.resize(to);
    gone_.assign(to, false);
    gone_count_ = 0;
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
  std::vector<std::uint64_t> seqs_;  // each held event's sequence number, ascending
  std::vector<bool> gone_;           // left out by the thinning rule, not compacted away yet
  std::size_t gone_count_ = 0;
  std::uint64_t next_seq_ = 0;
  history::Thinner thinner_;
  std::vector<std::uint64_t> drops_;
  std::set<std::string> booked_;
  std::set<std::string> ended_;
};

} // namespace

proto::Recorder spawn_recorder(caf::actor_system& sys, Environment env, std::shared_ptr<RunProgress> progress,
                               std::shared_ptr<history::LiveFeed> feed, RecorderStart start) {
  return spawn_counted<RecorderActor>(sys, std::move(env), std::move(progress), std::move(feed), std::move(start));
}

} // namespace hemuro::actors
