#pragma once
// The run's events as they happen, from its recorder to whoever watches the run
// live (the dashboard): a bounded, thread-safe queue. The recorder never waits
// for a watcher: publish() takes a short lock and returns; when the queue is
// full, the named overflow policy says what is lost, and every loss is counted.
// Each event carries its index in the recorder's order (every event recorded,
// before the history is thinned: history/thinning.hpp), so a consumer sees
// where events were lost.
//
//   recorder --publish(index, event)--> LiveFeed --take(max, wait)--> consumer thread
//   runtime  --close()-----------------> (the run has ended: take() returns what is left, then nothing)

#include "history/event.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string_view>
#include <vector>

namespace hemuro::history {

enum class Overflow : std::uint8_t {
  discard_new,     // a full queue refuses the new event and keeps the ones waiting
  overrun_oldest,  // a full queue drops its oldest waiting event for the new one
};

std::string_view to_string(Overflow policy);

struct FedEvent {
  std::uint64_t index = 0;   // in the recorder's order, from 0: every event recorded counts
  Event event;
};

struct FeedCounters {
  std::uint64_t published = 0;  // offered by the recorder
  std::uint64_t dropped = 0;    // lost to the overflow policy
  std::uint64_t taken = 0;      // handed to the consumer
};

class LiveFeed {
public:
  explicit LiveFeed(std::size_t capacity = 1 << 16, Overflow policy = Overflow::overrun_oldest);

  // The recorder's side: never waits for the consumer.
  void publish(std::uint64_t index, const Event& event);
  void close();

  // The consumer's side: appends up to `max` events to `out`, waiting up to `wait`
  // for the first; returns how many it appended (0: none came, or closed and empty).
  std::size_t take(std::vector<FedEvent>& out, std::size_t max, std::chrono::milliseconds wait);
  bool closed_and_empty() const;

  FeedCounters counters() const;
  std::size_t capacity() const { return ring_.size(); }
  Overflow policy() const { return policy_; }

private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<FedEvent> ring_;   // capacity slots; the waiting events are [head_, head_ + size_) modulo capacity
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  bool closed_ = false;
  std::size_t waiting_ = 0;      // consumers blocked in take(): only they need a wake-up
  Overflow policy_;
  FeedCounters counters_;
};

} // namespace hemuro::history
