#pragma once
// The run's events as the dashboard's clients read them: JSON lines
// (history/jsonl.hpp), each with its index in the run's history, appended by
// one feeder (the pump from the recorder's live feed, or a replay's file) and
// read by every client at its own cursor, never waiting for one another.
//
// A client's backlog is bounded: one more than `max_lag` events behind skips to
// the newest max_lag and is told how many it lost (counted per client and in
// total). The log keeps the newest `capacity` events for clients that join late.
//
//   feeder --append(json)--> EventLog <--read(cursor, max, lag, wait)-- client threads (one per SSE stream)
//   feeder --finish()------> (the run has ended: readers get what is left, then `finished`)

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace hemuro::web {

struct LogBatch {
  std::uint64_t first = 0;          // index of events.front() in the run's history
  std::vector<std::string> events;  // JSON objects, in order
  std::uint64_t skipped = 0;        // events this read passed over: the client lagged, or they left the log
  bool finished = false;            // the log is finished and the cursor at its end
};

struct LogCounters {
  std::uint64_t appended = 0;
  std::uint64_t delivered = 0;      // events handed to clients (each client counts)
  std::uint64_t skipped = 0;        // events clients lost to their bound
};

class EventLog {
public:
  explicit EventLog(std::size_t capacity = 1'000'000);

  void append(std::string json);
  void append(std::vector<std::string> json);  // in order, readers woken once
  void finish();

  // From `cursor` (updated past what is returned): up to `max_events`, waiting up to `wait` for the
  // first. Throws std::invalid_argument when max_events or max_lag is 0.
  LogBatch read(std::uint64_t& cursor, std::size_t max_events, std::size_t max_lag, std::chrono::milliseconds wait);

  std::uint64_t size() const;       // events appended so far
  bool finished() const;
  LogCounters counters() const;

private:
  mutable std::mutex mutex_;
  std::condition_variable grown_;
  std::deque<std::string> events_;  // indices [base_, base_ + events_.size())
  std::uint64_t base_ = 0;
  std::size_t capacity_;
  bool finished_ = false;
  LogCounters counters_;
};

} // namespace hemuro::web
