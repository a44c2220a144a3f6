#include "web/live_pump.hpp"

#include "history/jsonl.hpp"

#include <thread>

namespace hemuro::web {

namespace {
constexpr auto batch_interval = std::chrono::milliseconds(20);
}

LivePump::LivePump(std::shared_ptr<history::LiveFeed> feed, std::shared_ptr<EventLog> log, Observer observer)
  : feed_(std::move(feed)), log_(std::move(log)), observer_(std::move(observer)), thread_([this] { pump(); }) {}

LivePump::~LivePump() {
  if (thread_.joinable()) thread_.join();
}

void LivePump::pump() {
  std::vector<history::FedEvent> taken;
  std::uint64_t next = 0;
  for (;;) {
    taken.clear();
    if (feed_->take(taken, 4096, std::chrono::milliseconds(200)) == 0) {
      if (feed_->closed_and_empty()) break;
      continue;
    }
    std::vector<std::string> lines;
    lines.reserve(taken.size());
    for (const auto& fed : taken) {
      if (fed.index > next) gaps_ += fed.index - next;
      next = fed.index + 1;
      lines.push_back(history::to_json_line(fed.event));
      if (observer_) observer_(fed.event);
    }
    log_->append(std::move(lines));
    // Collect for a moment before the next take: the run then publishes without waking this thread
    // for every event (clients get at most one message per 100 ms anyway).
    if (taken.size() < 4096) std::this_thread::sleep_for(batch_interval);
  }
  log_->finish();
}

} // namespace hemuro::web
