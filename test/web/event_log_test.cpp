// The dashboard's event log: each client at its own cursor, bounded by its lag, losses counted.

#include "web/event_log.hpp"

#include <gtest/gtest.h>

#include <thread>

using namespace hemuro;
using namespace std::chrono_literals;

namespace {

void fill(web::EventLog& log, int from, int to) {
  for (int i = from; i < to; ++i) log.append("{\"i\":" + std::to_string(i) + "}");
}

} // namespace

TEST(EventLog, ClientsReadAtTheirOwnCursorsInBatches) {
  web::EventLog log;
  fill(log, 0, 10);
  std::uint64_t a = 0, b = 0;
  auto first = log.read(a, 4, 100, 0ms);
  EXPECT_EQ(first.first, 0u);
  ASSERT_EQ(first.events.size(), 4u);
  EXPECT_EQ(first.events[3], "{\"i\":3}");
  EXPECT_EQ(a, 4u);
  auto all = log.read(b, 100, 100, 0ms);
  EXPECT_EQ(all.events.size(), 10u);
  EXPECT_FALSE(all.finished);
  auto rest = log.read(a, 100, 100, 0ms);
  EXPECT_EQ(rest.first, 4u);
  EXPECT_EQ(rest.events.size(), 6u);
  EXPECT_EQ(log.counters().delivered, 20u);
  EXPECT_EQ(log.counters().skipped, 0u);
}

TEST(EventLog, AClientTooFarBehindLosesTheOldestAndIsToldHowMany) {
  web::EventLog log;
  fill(log, 0, 1000);
  std::uint64_t slow = 0;
  auto batch = log.read(slow, 10, 100, 0ms);
  EXPECT_EQ(batch.skipped, 900u);
  EXPECT_EQ(batch.first, 900u);
  EXPECT_EQ(batch.events.front(), "{\"i\":900}");
  EXPECT_EQ(log.counters().skipped, 900u);
  auto next = log.read(slow, 10, 100, 0ms);
  EXPECT_EQ(next.skipped, 0u) << "within its bound again";
}

TEST(EventLog, KeepsItsNewestCapacityForLateClients) {
  web::EventLog log(5);
  fill(log, 0, 8);
  EXPECT_EQ(log.size(), 8u);
  std::uint64_t late = 0;
  auto batch = log.read(late, 100, 100, 0ms);
  EXPECT_EQ(batch.skipped, 3u);
  EXPECT_EQ(batch.first, 3u);
  EXPECT_EQ(batch.events.size(), 5u);
}

TEST(EventLog, AReaderWaitsForTheNextEventAndLearnsTheEnd) {
  web::EventLog log;
  std::uint64_t cursor = 0;
  std::thread feeder([&] {
    std::this_thread::sleep_for(20ms);
    fill(log, 0, 1);
    std::this_thread::sleep_for(20ms);
    log.finish();
  });
  auto got = log.read(cursor, 10, 10, 10s);
  EXPECT_EQ(got.events.size(), 1u);
  auto end = log.read(cursor, 10, 10, 10s);
  feeder.join();
  EXPECT_TRUE(end.events.empty());
  EXPECT_TRUE(end.finished);
  std::uint64_t beyond = 1000;  // a client's own resume point past the end
  EXPECT_TRUE(log.read(beyond, 10, 10, 0ms).finished);
  EXPECT_EQ(beyond, 1u);
  EXPECT_THROW(log.read(cursor, 0, 10, 0ms), std::invalid_argument);
  EXPECT_THROW(web::EventLog(0), std::invalid_argument);
}
