#pragma once
// One client's server-sent events over the run's event log (web/event_log.hpp), as the dashboard's
// server asks for them (web/http/response.hpp's EventStream): at most one message per `interval`,
// up to `batch` events each, the oldest lost past `max_lag` (the client is told how many), a comment
// now and then while nothing happens (so that proxies and the page see the stream alive), and
// `finished` once the log is finished and read to its end, after which the stream is done.
//
//   message:  id: <cursor>\nevent: events\ndata: {"first": N, "events": [...]}\n\n
//             event: dropped\ndata: {"count": N}\n\n
//             event: finished\ndata: {}\n\n
//             : waiting\n\n

#include "web/event_log.hpp"
#include "web/http/response.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

namespace hemuro::web {

struct StreamCounters {
  std::atomic<std::uint64_t> opened{0}, open{0}, events_dropped{0};
};

struct StreamPace {
  std::size_t max_lag = 50'000;                    // [events]
  std::size_t batch = 2'000;                       // [events] at most per message
  std::chrono::milliseconds interval{100};         // at least this long between messages
  std::chrono::milliseconds heartbeat{5'000};      // a comment after this long without a message
};

class LogStream : public http::EventStream {
public:
  LogStream(std::shared_ptr<EventLog> log, std::uint64_t cursor, StreamPace pace, std::shared_ptr<StreamCounters> counters);
  ~LogStream() override;

  std::string next(http::Clock::time_point now) override;
  bool done() const override { return finished_; }

private:
  std::shared_ptr<EventLog> log_;
  std::uint64_t cursor_;
  StreamPace pace_;
  std::shared_ptr<StreamCounters> counters_;
  http::Clock::time_point last_read_{};
  http::Clock::time_point last_sent_;
  bool finished_ = false;
};

} // namespace hemuro::web
