// The recorder's live feed: bounded, never waiting for its consumer, every loss counted by its policy;
// and a mission's goals as its mission_submitted event carries them.

#include "history/live_feed.hpp"
#include "history/mission_goals.hpp"

#include <gtest/gtest.h>

#include <thread>

using namespace hemuro;
using namespace std::chrono_literals;

namespace {

history::Event at(double t) {
  history::Event e;
  e.time = t;
  e.kind = history::Kind::robot_sample;
  return e;
}

std::vector<double> times(const std::vector<history::FedEvent>& fed) {
  std::vector<double> out;
  for (const auto& f : fed) out.push_back(f.event.time);
  return out;
}

} // namespace

TEST(LiveFeed, OverrunOldestKeepsTheNewestAndCountsWhatItLost) {
  history::LiveFeed feed(3, history::Overflow::overrun_oldest);
  for (int i = 0; i < 5; ++i) feed.publish(i, at(i));
  std::vector<history::FedEvent> out;
  EXPECT_EQ(feed.take(out, 10, 0ms), 3u);
  EXPECT_EQ(times(out), (std::vector<double>{2, 3, 4}));
  EXPECT_EQ(out.front().index, 2u);
  const auto c = feed.counters();
  EXPECT_EQ(c.published, 5u);
  EXPECT_EQ(c.dropped, 2u);
  EXPECT_EQ(c.taken, 3u);
}

TEST(LiveFeed, DiscardNewKeepsTheWaitingEvents) {
  history::LiveFeed feed(2, history::Overflow::discard_new);
  for (int i = 0; i < 4; ++i) feed.publish(i, at(i));
  std::vector<history::FedEvent> out;
  feed.take(out, 10, 0ms);
  EXPECT_EQ(times(out), (std::vector<double>{0, 1}));
  EXPECT_EQ(feed.counters().dropped, 2u);
}

TEST(LiveFeed, TakesAtMostWhatIsAskedInOrderAndWrapsAround) {
  history::LiveFeed feed(4);
  std::vector<history::FedEvent> out;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 3; ++i) feed.publish(round * 3 + i, at(round * 3 + i));
    out.clear();
    EXPECT_EQ(feed.take(out, 2, 0ms), 2u);
    EXPECT_EQ(feed.take(out, 2, 0ms), 1u);
    EXPECT_EQ(times(out), (std::vector<double>{round * 3.0, round * 3.0 + 1, round * 3.0 + 2}));
  }
  EXPECT_EQ(feed.counters().dropped, 0u);
}

TEST(LiveFeed, ACloseWakesAWaitingConsumerAndLaterEventsAreDroppedCounted) {
  history::LiveFeed feed(8);
  std::thread closer([&] {
    std::this_thread::sleep_for(20ms);
    feed.close();
  });
  std::vector<history::FedEvent> out;
  EXPECT_EQ(feed.take(out, 8, 10s), 0u);  // woken by the close, not the timeout
  closer.join();
  EXPECT_TRUE(feed.closed_and_empty());
  feed.publish(0, at(0));
  EXPECT_EQ(feed.counters().dropped, 1u);
  EXPECT_THROW(history::LiveFeed(0), std::invalid_argument);
}

TEST(LiveFeed, APublisherNeverWaitsForAConsumerThatDoesNotTake) {
  history::LiveFeed feed(16);
  for (int i = 0; i < 100000; ++i) feed.publish(i, at(i));  // nobody takes: returns, losing all but 16
  EXPECT_EQ(feed.counters().dropped, 100000u - 16u);
}

TEST(MissionGoals, RoundTripThroughTheEventsDetail) {
  const std::vector<planning::Goal> goals{{"Room01", {10.5, 5.5, 0}}, {"Reception", {0, 2, 0.25}}};
  const auto back = history::goals_of_detail(history::goals_detail(goals));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[1].name, "Reception");
  EXPECT_DOUBLE_EQ((*back)[1].position.z, 0.25);
  EXPECT_FALSE(history::goals_of_detail(""));
  EXPECT_FALSE(history::goals_of_detail("[{\"name\":\"A\",\"at\":[1,2]}]"));
  EXPECT_FALSE(history::goals_of_detail("[{\"name\":\"A\",\"at\":[1,\"x\",2]}]"));
}
