#pragma once
// The dashboard's web server (cpp-httplib): the page and its assets (the
// project's own, embedded: web/page/), the scene, the run's events as
// server-sent events, and, for a live run, the page's requests to the run
// through runtime::RunControl (missions through the owners' intake, the clock's
// pause). A replay serves the same page over a finished run's events.
//
//   GET  /                      the page (index.html), /app.js, /style.css
//   GET  /api/scene             the scene (web/scene.hpp) and the mode: live | replay
//   GET  /api/status            paused, can_pause, ended, events so far, clients, drops
//   GET  /api/events?from=N     text/event-stream: `events` {first, events: [...]}, `dropped` {count},
//                               `finished` {}; resumes at Last-Event-ID
//   GET  /api/missions          every owner's missions (ListMissions)          live only
//   POST /api/missions          add one (web/page_requests.hpp)                live only
//   POST /api/missions/cancel   withdraw one                                   live only
//   POST /api/clock             pause or resume virtual time                   live only
//
// With a token, every request must carry it (?token=, `Authorization: Bearer`, or the cookie the
// server sets once it was given): 401 otherwise. POST bodies must be JSON (Content-Type
// application/json, so that no other site's form can post), at most max_request_body bytes.
// Each SSE client reads the event log at its own pace, on a thread of its own (the run never waits
// for one): behind by more than max_lag events, it loses the oldest and is told how many.

#include "runtime/run_control.hpp"
#include "web/access.hpp"
#include "web/event_log.hpp"
#include "web/scene.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

namespace httplib {
class Server;
}

namespace hemuro::web {

struct DashboardOptions {
  Endpoint endpoint;
  std::string token;               // required on every request when not empty
  std::size_t max_lag = 50'000;    // [events] a client's bound
  std::size_t batch = 2'000;       // [events] at most per server-sent message
  std::chrono::milliseconds interval{100};  // at least this long between a client's messages (a page
                                   // redraws at most so often; fewer wake-ups compete with the run)
  std::size_t threads = 48;        // the server's; each SSE client holds one while connected
};

struct DashboardCounters {
  std::uint64_t requests = 0;
  std::uint64_t refused = 0;       // without the token
  std::uint64_t bad_requests = 0;  // refused for their body (4xx)
  std::uint64_t streams_opened = 0;
  std::uint64_t streams_open = 0;
  std::uint64_t events_dropped = 0;  // events SSE clients lost to max_lag
};

class Dashboard {
public:
  // control: null for a replay (the page then offers no steering).
  Dashboard(Scene scene, std::shared_ptr<EventLog> log, std::shared_ptr<runtime::RunControl> control,
            DashboardOptions options);
  ~Dashboard();
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  // Binds and serves on threads of its own; returns the port. Throws std::runtime_error when it cannot bind.
  int start();
  void stop();

  // http://host:port/ with ?token= when there is one.
  std::string url() const;
  DashboardCounters counters() const;

private:
  void route();
  std::string status_json() const;

  Scene scene_;
  std::string scene_json_;
  std::shared_ptr<EventLog> log_;
  std::shared_ptr<runtime::RunControl> control_;
  DashboardOptions options_;
  std::unique_ptr<httplib::Server> server_;
  std::thread listener_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> next_mission_{1};
  struct AtomicCounters {
    std::atomic<std::uint64_t> requests{0}, refused{0}, bad_requests{0}, streams_opened{0}, streams_open{0},
      events_dropped{0};
  };
  AtomicCounters counters_;
};

} // namespace hemuro::web
