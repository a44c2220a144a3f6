// The dashboard server's request reader: requests whole or in pieces, pipelined, and every malformed
// or oversized one refused with its status and a message; fuzzed bytes never crash it.

#include "web/http/request.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

using namespace hemuro::web::http;
using ::testing::HasSubstr;

namespace {

RequestReader::State fed(RequestReader& r, std::string_view bytes) { return r.feed(bytes); }

RequestFailure failure_of(std::string_view bytes, RequestLimits limits = {}) {
  RequestReader r(limits);
  EXPECT_EQ(r.feed(bytes), RequestReader::State::failed) << bytes;
  return r.failure();
}

} // namespace

TEST(HttpRequest, AGetWithAQueryAndHeaders) {
  RequestReader r;
  ASSERT_EQ(fed(r, "GET /api/events%2Fx?from=12&token=a%20b+c&from=99 HTTP/1.1\r\nHost: x\r\nLast-Event-ID:  7 \r\n\r\n"),
            RequestReader::State::complete);
  const Request q = r.take();
  EXPECT_EQ(q.method, "GET");
  EXPECT_EQ(q.path, "/api/events/x");
  EXPECT_EQ(q.param("from"), "12") << "the first of repeated names";
  EXPECT_EQ(q.param("token"), "a b c");
  EXPECT_EQ(q.header("last-event-id"), "7");
  EXPECT_EQ(q.header("LAST-EVENT-ID"), "7");
  EXPECT_EQ(q.header("Cookie"), "");
  EXPECT_TRUE(q.keep_alive);
  EXPECT_FALSE(r.started()) << "nothing after it";
}

TEST(HttpRequest, ABodyByteByByteThenAPipelinedRequest) {
  const std::string both = "POST /api/clock HTTP/1.1\r\nContent-Type: application/json\r\nContent-Length: 15\r\n\r\n"
                           "{\"paused\":true}GET / HTTP/1.0\r\n\r\n";
  RequestReader r;
  std::size_t i = 0;
  for (; i < both.size() && r.state() == RequestReader::State::need_more; ++i) r.feed(both.substr(i, 1));
  ASSERT_EQ(r.state(), RequestReader::State::complete);
  EXPECT_EQ(i, both.find("GET /")) << "complete at the body's last byte";
  const Request post = r.take();
  EXPECT_EQ(post.body, "{\"paused\":true}");
  r.feed(both.substr(i));
  ASSERT_EQ(r.state(), RequestReader::State::complete);
  const Request get = r.take();
  EXPECT_EQ(get.path, "/");
  EXPECT_FALSE(get.keep_alive) << "HTTP/1.0 closes unless asked";
  RequestReader close;
  close.feed("GET / HTTP/1.1\r\nConnection: Keep-Alive, close\r\n\r\n");
  EXPECT_FALSE(close.take().keep_alive);
}

TEST(HttpRequest, MalformedAndOversizedRequestsAreRefusedWithTheirStatus) {
  EXPECT_EQ(failure_of("GARBAGE\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("GET /a b HTTP/1.1\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("GET http://x/ HTTP/1.1\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("GET / HTTP/2.0\r\n\r\n").status, 505);
  EXPECT_EQ(failure_of("GET / HTTP/1.1\r\n folded: yes\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("GET / HTTP/1.1\r\nno colon\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("POST / HTTP/1.1\r\nContent-Length: 3\r\nContent-Length: 4\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("POST / HTTP/1.1\r\nContent-Length: -3\r\n\r\n").status, 400);
  EXPECT_EQ(failure_of("POST / HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n").status, 501);
  const auto big = failure_of("POST / HTTP/1.1\r\nContent-Length: 16385\r\n\r\n");
  EXPECT_EQ(big.status, 413);
  EXPECT_THAT(big.message, HasSubstr("larger than 16384 bytes"));
  EXPECT_EQ(failure_of("GET / HTTP/1.1\r\nX: " + std::string(9000, 'a') + "\r\n\r\n").status, 431);
  RequestReader endless;
  for (int i = 0; i < 100 && endless.state() == RequestReader::State::need_more; ++i) endless.feed(std::string(100, 'a'));
  EXPECT_EQ(endless.state(), RequestReader::State::failed) << "a head without an end is cut at its bound";
  EXPECT_EQ(endless.failure().status, 431);
  std::string many = "GET / HTTP/1.1\r\n";
  for (int i = 0; i < 70; ++i) many += "X" + std::to_string(i) + ": 1\r\n";
  EXPECT_EQ(failure_of(many + "\r\n").status, 431);
}

TEST(HttpRequest, FuzzedBytesAreACompleteRequestANeedForMoreOrAFailureNeverACrash) {
  const std::string good = "POST /api/missions?token=abc HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                           "Content-Length: 12\r\n\r\n{\"task\":\"x\"}";
  std::mt19937 rng(5);
  std::size_t failed = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string bytes = good;
    for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng() % 256);
    if (i % 3 == 0) bytes.resize(rng() % bytes.size());
    RequestReader r;
    for (std::size_t at = 0; at < bytes.size() && r.state() == RequestReader::State::need_more;) {
      const std::size_t n = 1 + rng() % 16;
      r.feed(std::string_view(bytes).substr(at, n));
      at += n;
    }
    if (r.state() == RequestReader::State::failed) {
      ++failed;
      const int s = r.failure().status;
      ASSERT_TRUE(s == 400 || s == 413 || s == 431 || s == 501 || s == 505) << s;
      ASSERT_FALSE(r.failure().message.empty());
    } else if (r.state() == RequestReader::State::complete) {
      const Request q = r.take();
      ASSERT_LE(q.body.size(), RequestLimits{}.max_body);
      ASSERT_EQ(q.path.empty(), false);
    }
  }
  EXPECT_GT(failed, 1000u);
}
