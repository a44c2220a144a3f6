// The robot's side of a charging auction, transition by transition
// (planning/charging_session.hpp).

#include "planning/charging_session.hpp"

#include <gtest/gtest.h>

using namespace hemuro::planning;
using namespace hemuro::planning::charge;

namespace {

template <class T>
std::vector<T> all(const Actions& actions) {
  std::vector<T> out;
  for (const auto& a : actions)
    if (auto* x = std::get_if<T>(&a)) out.push_back(*x);
  return out;
}

SpotOffer offer(std::string station, double cost, Position at = {}) {
  return SpotOffer{std::move(station), "Spot1", at, cost, 0};
}

struct SessionTest : ::testing::Test {
  ChargingSession session{"Thor", 5.0, 2.0};
  Position here{0, 0, 0};

  void bid(std::vector<SpotOffer> offers) {
    session.begin("low", 10.0);
    for (const auto& o : offers) session.on_offer(o);
  }
};

} // namespace

TEST_F(SessionTest, BeginAsksEveryStationAndClosesAfterTheBidWindow) {
  const auto out = session.begin("low", 10.0);
  EXPECT_EQ(session.request(), "Thor#1");
  EXPECT_EQ(all<SendRequests>(out).size(), 1u);
  ASSERT_EQ(all<Timer>(out).size(), 1u);
  EXPECT_DOUBLE_EQ(all<Timer>(out)[0].at, 15.0);
  EXPECT_TRUE(session.begin("low", 11.0).empty()) << "one auction at a time";
}

// At the responsive pace the bids close once every station asked has answered, a bid or a refusal
// (each station once), not at the end of the bid window; by default only the window closes them.
TEST_F(SessionTest, TheBidsMayCloseOnceEveryStationAskedHasAnswered) {
  ChargingSession quick{"Thor", 5.0, 2.0, true};
  quick.begin("low", 10.0);
  EXPECT_FALSE(quick.answered_by_all()) << "not known yet how many stations were asked";
  quick.on_asked("Thor#1", 3);
  quick.on_offer(offer("A", 2.0));
  quick.on_offer(offer("A", 2.0));
  quick.on_refusal("Thor#1", "B", "no spot for this model", here, 1.0, 10.2);
  EXPECT_FALSE(quick.answered_by_all()) << "C has not answered, and A counts once";
  quick.on_refusal("Thor#2", "C", "no spot", here, 1.0, 10.3);
  EXPECT_FALSE(quick.answered_by_all()) << "an answer to another request";
  quick.on_offer(offer("C", 1.0));
  EXPECT_TRUE(quick.answered_by_all());
  EXPECT_EQ(all<SendAward>(quick.close_bids("Thor#1", here, 1.0, 10.4)).at(0).station, "C");
  EXPECT_FALSE(quick.answered_by_all()) << "closed";

  bid({offer("A", 2.0)});
  session.on_asked("Thor#1", 1);
  EXPECT_FALSE(session.answered_by_all()) << "the thesis's pace: the window closes the bids";
}

TEST_F(SessionTest, TheCheapestOfferIsAwardedTiesToTheEarliest) {
  bid({offer("Far", 9.0), offer("Near", 2.0, {3, 4, 0}), offer("AlsoNear", 2.0)});
  const auto out = session.close_bids("Thor#1", here, 1.0, 15.0);
  ASSERT_EQ(all<SendAward>(out).size(), 1u);
  EXPECT_EQ(all<SendAward>(out)[0].station, "Near");
  EXPECT_DOUBLE_EQ(all<SendAward>(out)[0].eta, 7.5) << "5 m at 1 m/s, with a 1.5 margin";
}

TEST_F(SessionTest, ARefusalOrASilentStationMovesToTheNextCheapest) {
  bid({offer("A", 1.0), offer("B", 2.0), offer("C", 3.0)});
  session.close_bids("Thor#1", here, 1.0, 15.0);
  const auto refused = session.on_refusal("Thor#1", "A", "spot taken meanwhile", here, 1.0, 15.5);
  EXPECT_EQ(all<SendAward>(refused).at(0).station, "B");
  EXPECT_TRUE(session.award_window_passed("Thor#1", 1, here, 1.0, 17.0).empty()) << "A's window is stale";
  const auto silent = session.award_window_passed("Thor#1", 2, here, 1.0, 17.5);
  EXPECT_EQ(all<SendAward>(silent).at(0).station, "C");
}

TEST_F(SessionTest, NoOfferLeftEndsTheAuction) {
  bid({});
  const auto out = session.close_bids("Thor#1", here, 1.0, 15.0);
  ASSERT_EQ(all<Log>(out).size(), 1u);
  EXPECT_EQ(all<Log>(out)[0].milestone, Milestone::no_offer);
  EXPECT_FALSE(session.active());
}

TEST_F(SessionTest, AnAcceptedSpotLapsesWhenNeverReachedAndTheSpotIsTold) {
  bid({offer("A", 1.0)});
  session.close_bids("Thor#1", here, 1.0, 15.0);
  const auto out = session.on_accept({"Thor#1", "A", "A/Spot1", {1, 0, 0}, 0.0, 60.0}, 15.5);
  ASSERT_EQ(all<Granted>(out).size(), 1u);
  const auto lapse = all<Timer>(out).at(0);
  EXPECT_DOUBLE_EQ(lapse.at, 60.0);
  const auto lapsed = session.lapse("Thor#1", lapse.token);
  EXPECT_EQ(all<SendAbort>(lapsed).size(), 1u);
  EXPECT_EQ(all<Finished>(lapsed).size(), 1u);
  EXPECT_FALSE(all<Finished>(lapsed)[0].full);
  EXPECT_FALSE(session.active());
}

TEST_F(SessionTest, DockingStartsChargingUntilCompleteAndAnOldLapseIsStale) {
  bid({offer("A", 1.0)});
  session.close_bids("Thor#1", here, 1.0, 15.0);
  const auto accepted = session.on_accept({"Thor#1", "A", "A/Spot1", {1, 0, 0}, 0.0, 60.0}, 15.5);
  const auto docked = session.on_docked("Thor#1", 20.0, 30.0);
  EXPECT_EQ(all<SendArrived>(docked).size(), 1u);
  EXPECT_DOUBLE_EQ(all<Timer>(docked).at(0).at, 30.0 + 2 * 20.0 + 60.0);
  EXPECT_TRUE(session.lapse("Thor#1", all<Timer>(accepted).at(0).token).empty());
  const auto done = session.on_complete("Thor#1", true, {});
  EXPECT_TRUE(all<Finished>(done).at(0).full);
  EXPECT_EQ(all<Log>(done).at(0).milestone, Milestone::completed);
  EXPECT_FALSE(session.active());
  session.begin("low", 200.0);
  EXPECT_EQ(session.request(), "Thor#2");
}

TEST_F(SessionTest, ALostArrivalIsSentAgainUntilTheBatteryRises) {
  bid({offer("A", 1.0)});
  session.close_bids("Thor#1", here, 1.0, 15.0);
  session.on_accept({"Thor#1", "A", "A/Spot1", {1, 0, 0}, 0.0, 60.0}, 15.5);
  const auto docked = session.on_docked("Thor#1", 20.0, 30.0);
  const auto retry = all<Timer>(docked).at(1);
  EXPECT_EQ(retry.kind, ChargeTimerKind::arrival_retry);
  EXPECT_DOUBLE_EQ(retry.at, 30.0 + ChargingSession::arrival_retry_period);
  const auto again = session.arrival_retry("Thor#1", retry.token, retry.at);
  EXPECT_EQ(all<SendArrived>(again).size(), 1u);
  EXPECT_DOUBLE_EQ(all<Timer>(again).at(0).at, retry.at + ChargingSession::arrival_retry_period);
  session.on_charging("Thor#1");
  EXPECT_TRUE(session.arrival_retry("Thor#1", retry.token, retry.at + 5.0).empty()) << "the spot charges";
  EXPECT_TRUE(session.arrival_retry("Thor#1", retry.token + 7, retry.at + 5.0).empty());
}

TEST_F(SessionTest, CancellingAReservationFreesTheSpot) {
  bid({offer("A", 1.0)});
  session.close_bids("Thor#1", here, 1.0, 15.0);
  session.on_accept({"Thor#1", "A", "A/Spot1", {1, 0, 0}, 0.0, 60.0}, 15.5);
  const auto out = session.cancel("Thor#1", "mission failed");
  EXPECT_EQ(all<SendAbort>(out).size(), 1u);
  EXPECT_FALSE(session.active());
}
