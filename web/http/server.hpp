#pragma once
// The dashboard's HTTP/1.1 server: one thread that waits on every socket at
// once (poll), and a few workers for the routes that may wait (on the run).
// No connection holds a thread: an idle or slow client costs a socket and a
// buffer, an event stream is written by the same loop as its client takes it,
// so neither many stream clients nor many idle connections can starve a
// request (issue 23: 60 streams or 200 idle connections did with a thread per
// connection).
//
//   accept ──> reading ──complete──> a `now` route: answered on the loop ──> writing ──> reading (kept alive)
//      │          │                  a `worker` route: working ─answer─────┘         └─> closing (linger, close)
//      │          ├─ no request within idle_timeout: closed;  a request not complete within request_timeout: 408
//      │          └─ malformed: 4xx/5xx and closed                                   writing stalls past write_timeout: closed
//      └─ over max_connections, or max_per_address from one address: its oldest connection still reading
//         is closed for it; when every one is busy, 503 and closed
//   an answer with an EventStream ──> streaming: asked for bytes every tick while the client keeps up;
//         over max_streams: 503
//
// Bounds and timeouts are ServerLimits (defaults documented in docs/design.md, "The dashboard").

#include "web/http/request.hpp"
#include "web/http/response.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace hemuro::web::http {

struct ServerLimits {
  std::size_t max_connections = 512;                 // open at once
  std::size_t max_per_address = 32;                  // open at once from one client address
  std::size_t max_streams = 64;                      // event streams at once
  std::chrono::milliseconds idle_timeout{5000};      // a connection without a request (new or kept alive)
  std::chrono::milliseconds request_timeout{5000};   // from a request's first byte to its last
  std::chrono::milliseconds write_timeout{10000};    // an answer, or a stream's bytes, that the client does not take
  std::chrono::milliseconds tick{100};               // how often streams are asked for more
  std::size_t workers = 4;                           // threads for `worker` routes
  std::size_t max_queued = 256;                      // requests waiting for a worker
  RequestLimits request;
};

enum class Dispatch : std::uint8_t {
  now,     // quick and never waits: answered on the server's loop
  worker,  // may wait (for the run): answered on a worker
};

using Handler = std::function<Response(const Request&)>;

struct Route {
  std::string method;
  std::string path;
  Dispatch dispatch = Dispatch::now;
  Handler handler;
};

struct ServerCounters {
  std::uint64_t requests = 0;
  std::uint64_t malformed = 0;            // refused by the reader (4xx, 5xx), or timed out (408)
  std::uint64_t connections_accepted = 0;
  std::uint64_t connections_open = 0;
  std::uint64_t connections_refused = 0;  // 503 at accept: every connection of the client (or all) busy
  std::uint64_t connections_evicted = 0;  // closed for a newer one over a bound
  std::uint64_t connections_timed_out = 0;
  std::uint64_t streams_open = 0;
  std::uint64_t streams_refused = 0;      // over max_streams
  std::uint64_t queue_refused = 0;        // over max_queued
};

class Server {
public:
  // `before` runs first for every request, on the loop (the token check): an answer it gives is the answer.
  Server(std::vector<Route> routes, std::function<std::optional<Response>(const Request&)> before,
         ServerLimits limits = {});
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds (listener.hpp: exclusively) and serves on threads of its own; returns the port. Throws
  // std::runtime_error naming the address and the cause when it cannot bind.
  int start(const std::string& host, int port);
  void stop();

  ServerCounters counters() const;

private:
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

} // namespace hemuro::web::http
