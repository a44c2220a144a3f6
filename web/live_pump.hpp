#pragma once
// Moves a live run's events from the recorder's feed (history/live_feed.hpp)
// into the dashboard's event log, as JSON lines, on a thread of its own; the
// log is finished once the feed is closed (the run has ended) and drained. An
// observer, when given, sees every event on the pump's thread (the intake's
// gate learns there which missions have ended).

#include "history/live_feed.hpp"
#include "web/event_log.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

namespace hemuro::web {

class LivePump {
public:
  using Observer = std::function<void(const history::Event&)>;
  LivePump(std::shared_ptr<history::LiveFeed> feed, std::shared_ptr<EventLog> log, Observer observer = {});
  ~LivePump();  // waits for the feed to close and drain
  LivePump(const LivePump&) = delete;
  LivePump& operator=(const LivePump&) = delete;

  // Events the feed lost before the pump took them (its overflow policy), as far as the indices tell.
  std::uint64_t gaps() const { return gaps_.load(); }

private:
  void pump();

  std::shared_ptr<history::LiveFeed> feed_;
  std::shared_ptr<EventLog> log_;
  Observer observer_;
  std::atomic<std::uint64_t> gaps_{0};
  std::thread thread_;
};

} // namespace hemuro::web
