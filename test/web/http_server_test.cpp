// The dashboard's server over loopback, with raw sockets playing slow, idle, many and greedy
// clients: exclusive binds, routes, keep-alive, timeouts, the bounds per address and in all, and
// streams written by the loop.

#include "test/web/raw_client.hpp"
#include "web/http/server.hpp"

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

using namespace hemuro::web::http;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

namespace {

using namespace hemuro::test;

const std::string get_ping = "GET /ping HTTP/1.1\r\nHost: x\r\n\r\n";

// A stream that says "tick" every time it is asked while `on`, and is done once `done` is set.
// Ticks until told it is done, then gives its last chunk; it is done once that chunk was taken (the flag read
// once per chunk: a stream told between a chunk and the server's question still gives its last one).
struct Ticks : EventStream {
  std::atomic<bool>* done_flag;
  std::atomic<bool> gave_last{false};
  explicit Ticks(std::atomic<bool>* d) : done_flag(d) {}
  std::string next(Clock::time_point) override {
    if (!done_flag->load()) return "data: tick\n\n";
    gave_last = true;
    return "data: last\n\n";
  }
  bool done() const override { return gave_last.load(); }
};

struct Fixture {
  std::atomic<bool> streams_done{false};
  std::atomic<int> slow_calls{0};
  std::atomic<bool> release{false};  // the slow route answers once it is set
  std::unique_ptr<Server> server;
  int port = 0;

  explicit Fixture(ServerLimits limits = {}) {
    std::vector<Route> routes;
    routes.push_back({"GET", "/ping", Dispatch::now, [](const Request& r) { return Response::json(200, "\"pong " + r.remote + "\""); }});
    routes.push_back({"POST", "/echo", Dispatch::worker, [](const Request& r) { return Response::json(200, r.body); }});
    routes.push_back({"GET", "/slow", Dispatch::worker, [this](const Request&) {
                        ++slow_calls;
                        while (!release) std::this_thread::sleep_for(1ms);
                        return Response::json(200, "\"slept\"");
                      }});
    routes.push_back({"GET", "/stream", Dispatch::now, [this](const Request&) {
                        Response r;
                        r.stream = std::make_shared<Ticks>(&streams_done);
                        return r;
                      }});
    server = std::make_unique<Server>(std::move(routes),
                                      [](const Request& r) -> std::optional<Response> {
                                        if (r.param("refuse") == "1") return Response::error(401, "no");
                                        return std::nullopt;
                                      },
                                      limits);
    port = server->start("127.0.0.1", 0);
  }
  ~Fixture() {
    release = true;
    server->stop();
  }
};

} // namespace

TEST(HttpServer, ASecondServerOnATakenPortFailsNamingTheCause) {
  Fixture first;
  Server second({}, {});
  try {
    second.start("127.0.0.1", first.port);
    FAIL() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("127.0.0.1:" + std::to_string(first.port)));
    EXPECT_THAT(e.what(), HasSubstr("Address already in use"));
  }
  Server nowhere({}, {});
  EXPECT_THROW(nowhere.start("203.0.113.7", 0), std::runtime_error) << "not an address of this machine";
}

TEST(HttpServer, RoutesKeepAliveWorkersAndTheirRefusals) {
  Fixture f;
  const int fd = connect_from("127.0.0.1", f.port);
  send_all(fd, get_ping);
  EXPECT_THAT(one_response(fd), HasSubstr("\"pong 127.0.0.1\""));
  send_all(fd, "POST /echo HTTP/1.1\r\nContent-Length: 5\r\n\r\nhello" + get_ping);  // pipelined
  const std::string both = read_until(fd, [](const std::string& s) { return s.find("pong") != std::string::npos; });
  EXPECT_LT(both.find("hello"), both.find("pong")) << "answers in the order asked, on one connection";
  send_all(fd, "GET /nothing HTTP/1.1\r\n\r\n");
  EXPECT_THAT(one_response(fd), HasSubstr("404"));
  send_all(fd, "POST /ping HTTP/1.1\r\n\r\n");
  EXPECT_THAT(one_response(fd), HasSubstr("405"));
  send_all(fd, "GET /ping?refuse=1 HTTP/1.1\r\n\r\n");
  EXPECT_THAT(one_response(fd), HasSubstr("401"));
  send_all(fd, "GET /ping HTTP/1.1\r\nConnection: close\r\n\r\n");
  EXPECT_THAT(one_response(fd), HasSubstr("Connection: close"));
  EXPECT_TRUE(closed_by_peer(fd));
  close(fd);
  const int bad = connect_from("127.0.0.1", f.port);
  send_all(bad, "BREW /pot HTTP/3.0\r\n\r\n");
  const std::string refused = read_until(bad);
  EXPECT_THAT(refused, HasSubstr("505 "));
  close(bad);
  EXPECT_GE(f.server->counters().malformed, 1u);
}

TEST(HttpServer, IdleAndSlowConnectionsAreTimedOut) {
  ServerLimits limits;
  limits.idle_timeout = 200ms;
  limits.request_timeout = 300ms;
  Fixture f(limits);
  const int idle = connect_from("127.0.0.1", f.port);
  const int slow = connect_from("127.0.0.1", f.port);
  send_all(slow, "GET /ping HTTP/1.1\r\nHo");
  EXPECT_TRUE(closed_by_peer(idle)) << "a connection that sends nothing is closed";
  const std::string told = read_until(slow);
  EXPECT_THAT(told, HasSubstr("408 ")) << "a request that does not complete is told why";
  close(idle);
  close(slow);
  EXPECT_GE(f.server->counters().connections_timed_out, 2u);
}

TEST(HttpServer, OneAddressCannotTakeEveryConnection) {
  ServerLimits limits;
  limits.max_per_address = 4;
  limits.max_streams = 100;
  Fixture f(limits);
  // Idle connections: a newer one from the same address takes the place of the oldest.
  std::vector<int> idle;
  for (int i = 0; i < 4; ++i) idle.push_back(connect_from("127.0.0.2", f.port));
  const int fresh = connect_from("127.0.0.2", f.port);
  send_all(fresh, get_ping);
  EXPECT_THAT(one_response(fresh), HasSubstr("pong 127.0.0.2"));
  EXPECT_TRUE(closed_by_peer(idle.front())) << "the oldest idle one was closed for it";
  EXPECT_GE(f.server->counters().connections_evicted, 1u);
  // Busy ones are not closed: beyond them, 503.
  std::vector<int> streams;
  for (int i = 0; i < 4; ++i) {
    streams.push_back(connect_from("127.0.0.3", f.port));
    send_all(streams.back(), "GET /stream HTTP/1.1\r\n\r\n");
    EXPECT_THAT(read_until(streams.back(), [](const std::string& s) { return s.find("tick") != std::string::npos; }),
                HasSubstr("text/event-stream"));
  }
  const int fifth = connect_from("127.0.0.3", f.port);
  EXPECT_THAT(read_until(fifth), HasSubstr("503 "));
  const int other = connect_from("127.0.0.4", f.port);
  send_all(other, get_ping);
  EXPECT_THAT(one_response(other), HasSubstr("pong 127.0.0.4")) << "other addresses are served";
  for (int fd : idle) close(fd);
  for (int fd : streams) close(fd);
  for (int fd : {fresh, fifth, other}) close(fd);
  EXPECT_EQ(f.server->counters().connections_refused, 1u);
}

TEST(HttpServer, StreamsAreBoundedAndEndWhenDone) {
  ServerLimits limits;
  limits.max_streams = 3;
  Fixture f(limits);
  std::vector<int> streams;
  for (int i = 0; i < 3; ++i) {
    streams.push_back(connect_from("127.0.0." + std::to_string(10 + i), f.port));
    send_all(streams.back(), "GET /stream HTTP/1.1\r\n\r\n");
  }
  for (int fd : streams) read_until(fd, [](const std::string& s) { return s.find("tick") != std::string::npos; });
  const int extra = connect_from("127.0.0.20", f.port);
  send_all(extra, "GET /stream HTTP/1.1\r\n\r\n");
  const std::string refused = one_response(extra);
  EXPECT_THAT(refused, HasSubstr("503 "));
  EXPECT_THAT(refused, HasSubstr("at most 3 event streams at once"));
  EXPECT_EQ(f.server->counters().streams_open, 3u);
  f.streams_done = true;
  for (int fd : streams) {
    EXPECT_THAT(read_until(fd), HasSubstr("data: last")) << "what a done stream gave is sent, then it closes";
    close(fd);
  }
  close(extra);
}

TEST(HttpServer, WorkersAnswerWhileTheLoopGoesOn) {
  ServerLimits limits;
  limits.workers = 1;
  Fixture f(limits);
  f.release = false;
  const int slow = connect_from("127.0.0.1", f.port);
  send_all(slow, "GET /slow HTTP/1.1\r\n\r\n");
  while (f.slow_calls == 0) std::this_thread::sleep_for(1ms);
  const int quick = connect_from("127.0.0.1", f.port);
  send_all(quick, get_ping);
  EXPECT_THAT(one_response(quick), HasSubstr("pong")) << "answered while the only worker waits";
  f.release = true;
  EXPECT_THAT(one_response(slow), HasSubstr("slept"));
  close(slow);
  close(quick);
}
