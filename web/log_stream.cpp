#include "web/log_stream.hpp"

namespace hemuro::web {

LogStream::LogStream(std::shared_ptr<EventLog> log, std::uint64_t cursor, StreamPace pace,
                     std::shared_ptr<StreamCounters> counters)
  : log_(std::move(log)), cursor_(cursor), pace_(pace), counters_(std::move(counters)), last_sent_(http::Clock::now()) {
  ++counters_->opened;
  ++counters_->open;
}

LogStream::~LogStream() { --counters_->open; }

std::string LogStream::next(http::Clock::time_point now) {
  if (finished_ || now < last_read_ + pace_.interval) return {};
  last_read_ = now;
  const LogBatch batch = log_->read(cursor_, pace_.batch, pace_.max_lag, std::chrono::milliseconds(0));
  std::string message;
  if (batch.skipped > 0) {
    counters_->events_dropped += batch.skipped;
    message += "event: dropped\ndata: {\"count\":" + std::to_string(batch.skipped) + "}\n\n";
  }
  if (!batch.events.empty()) {
    message += "id: " + std::to_string(cursor_) + "\nevent: events\ndata: {\"first\":" + std::to_string(batch.first) +
               ",\"events\":[";
    for (std::size_t i = 0; i < batch.events.size(); ++i) (message += i ? "," : "") += batch.events[i];
    message += "]}\n\n";
  }
  if (batch.finished) {
    message += "event: finished\ndata: {}\n\n";
    finished_ = true;
  }
  if (message.empty() && now >= last_sent_ + pace_.heartbeat) message = ": waiting\n\n";
  if (!message.empty()) last_sent_ = now;
  return message;
}

} // namespace hemuro::web
