#pragma once
// The dashboard's web server (web/http/server.hpp): the page and its assets
// (the project's own, embedded: web/page/), the scene, the run's events as
// server-sent events, and, for a live run, the page's requests to the run
// through runtime::RunControl (missions through the owners' intake, the clock's
// pause). A replay serves the same page over a finished run's events.
//
//   GET  /                      the page (index.html), /app.js, /style.css
//   GET  /api/scene             the scene (web/scene.hpp) and the mode: live | replay
//   GET  /api/status            paused, can_pause, ended, events so far, streams, drops
//   GET  /api/events?from=N     text/event-stream (web/log_stream.hpp); resumes at Last-Event-ID
//   GET  /api/missions          every owner's missions (ListMissions)          live only
//   POST /api/missions          add one (web/page_requests.hpp), within the intake's bounds (429 beyond:
//                               web/intake_gate.hpp)                          live only
//   POST /api/missions/cancel   withdraw one                                   live only
//   POST /api/clock             pause or resume virtual time                   live only
//
// With a token, every request must carry it (?token=, `Authorization: Bearer`, or the cookie the
// server sets once it was given): 401 otherwise. POST bodies must be JSON (Content-Type
// application/json, so that no other site's form can post), at most max_request_body bytes.
// No client holds a thread (web/http/server.hpp); the run never waits for one.

#include "runtime/run_control.hpp"
#include "web/access.hpp"
#include "web/event_log.hpp"
#include "web/http/server.hpp"
#include "web/intake_gate.hpp"
#include "web/log_stream.hpp"
#include "web/scene.hpp"

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hemuro::web {

struct DashboardOptions {
  Endpoint endpoint;
  std::string token;                    // required on every request when not empty (access.hpp: its rules)
  StreamPace stream;                    // each event stream's
  http::ServerLimits server;            // connections, streams, timeouts
  IntakeLimits intake;                  // missions added from outside, when `gate` is not given
  std::shared_ptr<IntakeGate> gate;     // shared with whoever tells it the missions' ends (the live pump)
};

struct DashboardCounters {
  std::uint64_t requests = 0;
  std::uint64_t refused = 0;          // without the token
  std::uint64_t bad_requests = 0;     // refused for their body (4xx)
  std::uint64_t intake_limited = 0;   // missions refused with 429 (web/intake_gate.hpp)
  std::uint64_t streams_opened = 0;
  std::uint64_t streams_open = 0;
  std::uint64_t events_dropped = 0;   // events stream clients lost to max_lag
  http::ServerCounters server;
};

class Dashboard {
public:
  // control: null for a replay (the page then offers no steering).
  Dashboard(Scene scene, std::shared_ptr<EventLog> log, std::shared_ptr<runtime::RunControl> control,
            DashboardOptions options);
  ~Dashboard();
  Dashboard(const Dashboard&) = delete;
  Dashboard& operator=(const Dashboard&) = delete;

  // Binds (exclusively: a second dashboard on the port fails) and serves on threads of its own;
  // returns the port. Throws std::runtime_error naming the address and the cause when it cannot bind.
  int start();
  void stop();

  // http://host:port/ with ?token= when there is one; for a wildcard host (0.0.0.0, ::), one per
  // address of this host (http/listener.hpp), others first.
  std::string url() const;
  std::vector<std::string> urls() const;
  DashboardCounters counters() const;
  const std::shared_ptr<IntakeGate>& gate() const { return gate_; }

private:
  std::vector<http::Route> routes();
  std::optional<http::Response> check_token(const http::Request& req);
  std::string status_json() const;

  Scene scene_;
  std::string scene_json_;
  std::shared_ptr<EventLog> log_;
  std::shared_ptr<runtime::RunControl> control_;
  DashboardOptions options_;
  std::shared_ptr<IntakeGate> gate_;
  std::shared_ptr<StreamCounters> streams_ = std::make_shared<StreamCounters>();
  std::unique_ptr<http::Server> server_;
  int port_ = 0;
  std::atomic<std::uint64_t> next_mission_{1};
  std::atomic<std::uint64_t> requests_{0}, refused_{0}, bad_requests_{0}, intake_limited_{0};
};

} // namespace hemuro::web
