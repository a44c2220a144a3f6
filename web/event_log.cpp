#include "web/event_log.hpp"

#include <algorithm>
#include <stdexcept>

namespace hemuro::web {

EventLog::EventLog(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("an event log needs a capacity of at least one event");
}

void EventLog::append(std::string json) {
  {
    std::lock_guard lock(mutex_);
    events_.push_back(std::move(json));
    ++counters_.appended;
    if (events_.size() > capacity_) {
      events_.pop_front();
      ++base_;
    }
  }
  grown_.notify_all();
}

void EventLog::append(std::vector<std::string> json) {
  {
    std::lock_guard lock(mutex_);
    for (auto& j : json) events_.push_back(std::move(j));
    counters_.appended += json.size();
    while (events_.size() > capacity_) {
      events_.pop_front();
      ++base_;
    }
  }
  grown_.notify_all();
}

void EventLog::finish() {
  {
    std::lock_guard lock(mutex_);
    finished_ = true;
  }
  grown_.notify_all();
}

LogBatch EventLog::read(std::uint64_t& cursor, std::size_t max_events, std::size_t max_lag,
                        std::chrono::milliseconds wait) {
  if (max_events == 0 || max_lag == 0) throw std::invalid_argument("an event log read needs max_events and max_lag > 0");
  std::unique_lock lock(mutex_);
  auto end = [this] { return base_ + events_.size(); };
  if (cursor >= end() && !finished_) grown_.wait_for(lock, wait, [&] { return cursor < end() || finished_; });
  LogBatch batch;
  cursor = std::min(cursor, end());
  const std::uint64_t oldest = std::max(base_, end() > max_lag ? end() - max_lag : 0);
  if (cursor < oldest) {
    batch.skipped = oldest - cursor;
    counters_.skipped += batch.skipped;
    cursor = oldest;
  }
  batch.first = cursor;
  const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(max_events, end() - cursor));
  batch.events.reserve(n);
  const auto from = events_.begin() + static_cast<std::ptrdiff_t>(cursor - base_);
  batch.events.assign(from, from + static_cast<std::ptrdiff_t>(n));
  cursor += n;
  counters_.delivered += n;
  batch.finished = finished_ && cursor == end();
  return batch;
}

std::uint64_t EventLog::size() const {
  std::lock_guard lock(mutex_);
  return base_ + events_.size();
}

bool EventLog::finished() const {
  std::lock_guard lock(mutex_);
  return finished_;
}

LogCounters EventLog::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

} // namespace hemuro::web
