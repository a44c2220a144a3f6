#include "history/live_feed.hpp"

#include <algorithm>
#include <stdexcept>

namespace hemuro::history {

std::string_view to_string(Overflow policy) {
  return policy == Overflow::discard_new ? "discard_new" : "overrun_oldest";
}

LiveFeed::LiveFeed(std::size_t capacity, Overflow policy) : ring_(capacity), policy_(policy) {
  if (capacity == 0) throw std::invalid_argument("a live feed needs a capacity of at least one event");
}

void LiveFeed::publish(std::uint64_t index, const Event& event) {
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    ++counters_.published;
    if (closed_) {
      ++counters_.dropped;
      return;
    }
    if (size_ == ring_.size()) {
      ++counters_.dropped;
      if (policy_ == Overflow::discard_new) return;
      head_ = (head_ + 1) % ring_.size();
      --size_;
    }
    FedEvent& slot = ring_[(head_ + size_) % ring_.size()];
    slot.index = index;
    slot.event = event;
    ++size_;
    wake = waiting_ > 0;
  }
  if (wake) ready_.notify_one();  // a wake-up is a system call: none while the consumer is busy
}

void LiveFeed::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::size_t LiveFeed::take(std::vector<FedEvent>& out, std::size_t max, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  if (size_ == 0 && !closed_) {
    ++waiting_;
    ready_.wait_for(lock, wait, [this] { return size_ > 0 || closed_; });
    --waiting_;
  }
  const std::size_t n = std::min(max, size_);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(std::move(ring_[head_]));
    head_ = (head_ + 1) % ring_.size();
  }
  size_ -= n;
  counters_.taken += n;
  return n;
}

bool LiveFeed::closed_and_empty() const {
  std::lock_guard lock(mutex_);
  return closed_ && size_ == 0;
}

FeedCounters LiveFeed::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

} // namespace hemuro::history
