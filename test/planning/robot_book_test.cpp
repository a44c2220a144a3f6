// The robot's book, transition by transition against the state diagram in
// planning/robot_book.hpp (and the robot's side in protocols/contract_net.hpp):
// what each event does, which messages and timers it sends out, what it
// journals, and how a restarted agent resumes from its journal.

#include "planning/robot_book.hpp"

#include "test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace hemuro::planning;
namespace act = hemuro::planning::robot;

namespace {

// Straight lines everywhere but where told: a leg that ends at `wall` is unreachable, one that ends at
// `unknown` needs the world.
class TestOracle : public PathOracle {
public:
  std::optional<Position> wall, unknown;
  std::optional<LegLength> length(const Leg& leg) const override {
    auto at = [&](const std::optional<Position>& p) {
      return p && std::abs(leg.to.x - p->x) < 1e-9 && std::abs(leg.to.y - p->y) < 1e-9;
    };
    if (at(unknown)) return std::nullopt;
    if (at(wall)) return LegLength{false, 0.0, "unreachable: no path"};
    return LegLength{true, std::hypot(leg.to.x - leg.from.x, leg.to.y - leg.from.y), {}};
  }
};

template <class T>
std::vector<T> all(const act::Actions& actions) {
  std::vector<T> out;
  for (const auto& a : actions)
    if (auto* x = std::get_if<T>(&a)) out.push_back(*x);
  return out;
}

template <class T>
T only(const act::Actions& actions) {
  auto xs = all<T>(actions);
  EXPECT_EQ(xs.size(), 1u) << "expected exactly one action of this kind";
  return xs.empty() ? T{} : xs.front();
}

template <class T>
bool has(const act::Actions& actions) {
  return !all<T>(actions).empty();
}

MissionOffer offer(std::string id, Position goal = {10, 0, 0}, double deadline = 100.0,
                   std::string task = "inspectPlace") {
  MissionOffer o;
  o.mission = std::move(id);
  o.task = std::move(task);
  o.goals = {{"G", goal}};
  o.deadline = deadline;
  return o;
}

struct RobotBookTest : ::testing::Test {
  std::shared_ptr<TestOracle> oracle = std::make_shared<TestOracle>();
  RobotBookSettings settings;
  std::unique_ptr<RobotBook> book;
  double now = 0.0;

  void make(RobotBookSettings s = {}, double battery = 100.0) {
    settings = s;
    RobotView v;
    v.battery = battery;
    book = std::make_unique<RobotBook>(
      RobotSelf{"R1", std::make_shared<RobotModel>(fixtures::generic_robot()), {0, 0, 0}, oracle}, settings, v);
  }
  void SetUp() override { make(); }

  act::Actions call(const MissionOffer& o, std::uint32_t auction = 1, double latency = 0.25) {
    return book->on_call({o, auction, "Owner", 5.0, false}, latency, now);
  }
  // Awards and starts `o`: the robot runs it.
  act::Actions award_and_start(const MissionOffer& o, std::uint32_t auction = 1) {
    book->on_award(o, auction, "Owner", now);
    return book->on_start(o.mission, auction, now, now);
  }
};

// -- calls --

TEST_F(RobotBookTest, ACallItsModelCannotDoIsRefusedForGoodAfterTheLatency) {
  const auto r = only<act::SendRefusal>(call(offer("M1", {10, 0, 0}, 100, "flyAround")));
  EXPECT_EQ(r.kind, RefusalKind::incapable);
  EXPECT_EQ(r.owner, "Owner");
  EXPECT_DOUBLE_EQ(r.delay, 0.25);
  EXPECT_NE(r.reason.find("cannot do task 'flyAround'"), std::string::npos);
}

TEST_F(RobotBookTest, AnAvailableRobotProposesItsPriceAfterTheLatency) {
  const auto p = only<act::SendProposal>(call(offer("M1")));
  EXPECT_EQ(p.mission, "M1");
  EXPECT_EQ(p.auction, 1u);
  EXPECT_DOUBLE_EQ(p.delay, 0.25);
  EXPECT_NEAR(p.duration, 10.0 + 1.0, 1e-9);           // 10 m at 1 m/s, then a 1 s picture
  EXPECT_NEAR(p.energy, 10 * 0.39683 + 1.0, 1e-9);
  EXPECT_NEAR(p.price, 0.5 * p.energy + 0.5 * p.duration / 100.0, 1e-9);
  EXPECT_FALSE(has<act::SendRefusal>(call(offer("M2"))));
}

TEST_F(RobotBookTest, RefusalsNameTheirKind) {
  oracle->wall = Position{20, 0, 0};
  EXPECT_EQ(only<act::SendRefusal>(call(offer("M1", {20, 0, 0}))).kind, RefusalKind::unreachable);
  EXPECT_EQ(only<act::SendRefusal>(call(offer("M2", {10, 0, 0}, 5.0))).kind, RefusalKind::deadline);
  make({}, 3.0);
  EXPECT_EQ(only<act::SendRefusal>(call(offer("M3"))).kind, RefusalKind::battery);
}

TEST_F(RobotBookTest, ABusyRobotRefusesCallsAsBusy) {
  award_and_start(offer("M1"));
  const auto r = only<act::SendRefusal>(call(offer("M2")));
  EXPECT_EQ(r.kind, RefusalKind::busy);
  EXPECT_EQ(r.reason, "busy: executing M1");
}

TEST_F(RobotBookTest, ALegTheOracleCannotPriceGoesToTheBidderAndItsAnswerIsTheBid) {
  oracle->unknown = Position{10, 0, 0};
  const auto ask = only<act::AskBidder>(call(offer("M1")));
  EXPECT_DOUBLE_EQ(ask.bound, 2.5);  // half the bid window
  BidderAnswer a;
  a.propose = true;
  a.energy = 5.0;
  a.duration = 20.0;
  const auto p = only<act::SendProposal>(book->on_bidder(ask.token, a, 1.0));
  EXPECT_DOUBLE_EQ(p.energy, 5.0);
  EXPECT_DOUBLE_EQ(p.delay, 0.25);
  EXPECT_TRUE(book->on_bidder(ask.token, a, 1.0).empty()) << "an answer counts once";
}

TEST_F(RobotBookTest, ABidderThatDoesNotAnswerIsARefusal) {
  oracle->unknown = Position{10, 0, 0};
  const auto ask = only<act::AskBidder>(call(offer("M1")));
  BidderAnswer a;
  a.answered = false;
  a.refusal = "timeout";
  const auto r = only<act::SendRefusal>(book->on_bidder(ask.token, a, 2.5));
  EXPECT_EQ(r.reason, "bidder unavailable: timeout");
}

// -- award, reservation, start --

TEST_F(RobotBookTest, AnAwardRePricedReservesTheRobotConfirmsAndArmsTheReservation) {
  const auto out = book->on_award(offer("M1"), 1, "Owner", 3.0);
  const auto c = only<act::SendConfirm>(out);
  EXPECT_EQ(c.mission, "M1");
  EXPECT_GT(c.duration, 0.0);
  EXPECT_EQ(only<act::StatusChanged>(out).status, RobotStatus::reserved);
  const auto t = only<act::Timer>(out);
  EXPECT_EQ(t.kind, act::TimerKind::unlock);
  EXPECT_DOUBLE_EQ(t.at, 3.0 + 2.0 * 2.0);
  EXPECT_TRUE(book->holds("M1", 1));
}

TEST_F(RobotBookTest, ARepeatedAwardIsConfirmedAgainAndChangesNothing) {
  book->on_award(offer("M1"), 1, "Owner", 0.0);
  const auto out = book->on_award(offer("M1"), 1, "Owner", 0.5);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(only<act::SendConfirm>(out).mission, "M1");
}

TEST_F(RobotBookTest, AnAwardWhileReservedForAnotherIsRefusedAsBusy) {
  book->on_award(offer("M1"), 1, "Owner", 0.0);
  EXPECT_EQ(only<act::SendRefusal>(book->on_award(offer("M2"), 1, "Owner", 0.0)).kind, RefusalKind::busy);
}

TEST_F(RobotBookTest, AReservationWithoutStartLapsesAfterTwiceTheAwardWindow) {
  const auto t = only<act::Timer>(book->on_award(offer("M1"), 1, "Owner", 0.0));
  const auto out = book->on_timer(t, t.at);
  EXPECT_EQ(only<act::StatusChanged>(out).status, RobotStatus::available);
  EXPECT_FALSE(book->holds("M1", 1));
  EXPECT_TRUE(book->can_take_work());
}

TEST_F(RobotBookTest, AStartOfTheReservedMissionRunsItAndJournalsItFirst) {
  book->on_award(offer("M1"), 1, "Owner", 0.0);
  const auto out = book->on_start("M1", 1, 0.0, 0.5);
  const auto j = only<act::Journal>(out);
  EXPECT_EQ(j.record.kind, WorkRecord::Kind::running);
  EXPECT_EQ(j.record.owner, "Owner");
  EXPECT_EQ(only<act::Began>(out).owner, "Owner");
  EXPECT_EQ(only<act::Execute>(out).offer.mission, "M1");
  EXPECT_EQ(only<act::StatusChanged>(out).status, RobotStatus::executing);
}

TEST_F(RobotBookTest, ARepeatedStartChangesNothing) {
  award_and_start(offer("M1"));
  EXPECT_TRUE(book->on_start("M1", 1, 0.0, 1.0).empty());
}

TEST_F(RobotBookTest, AStartWithoutReservationIsAnsweredWithFailureToItsSender) {
  const auto f = only<act::SendFailure>(book->on_start("M1", 1, 0.0, 0.0));
  EXPECT_EQ(f.owner, "") << "to the sender";
  EXPECT_EQ(f.reason, FailureReason::cancelled);
}

// -- outcomes --

TEST_F(RobotBookTest, AnEndedMissionIsJournaledReportedAndRepeatedUntilAcknowledged) {
  award_and_start(offer("M1"));
  const auto out = book->on_ended("M1", true, FailureReason::failure, {}, 11.0, 11.0);
  EXPECT_TRUE(only<act::Journal>(out).record.must_sync());
  EXPECT_DOUBLE_EQ(only<act::SendDone>(out).execution_time, 11.0);
  EXPECT_EQ(only<act::Ended>(out).ok, true);
  EXPECT_EQ(only<act::StatusChanged>(out).status, RobotStatus::available);
  auto t = only<act::Timer>(out);
  EXPECT_EQ(t.kind, act::TimerKind::report);
  EXPECT_DOUBLE_EQ(t.at, 11.0 + settings.report_period);
  // first repetition: sent again; second: the owner is looked up first
  auto again = book->on_timer(t, t.at);
  EXPECT_TRUE(has<act::SendDone>(again));
  t = only<act::Timer>(again);
  EXPECT_EQ(only<act::FindOwner>(book->on_timer(t, t.at)).owner, "Owner");
  EXPECT_TRUE(has<act::SendDone>(book->report_outcome("M1", 1, t.at)));
  // acknowledged: journaled, and the repetitions stop
  EXPECT_EQ(only<act::Journal>(book->on_ack("M1", 1)).record.kind, WorkRecord::Kind::acknowledged);
  EXPECT_FALSE(book->owes("M1", 1));
  EXPECT_TRUE(book->on_timer(t, t.at + 3.0).empty());
  EXPECT_TRUE(book->on_ack("M1", 1).empty()) << "a repeated ack changes nothing";
}

TEST_F(RobotBookTest, AnOutcomeNobodyAcknowledgesIsGivenUpAfterMaxReports) {
  RobotBookSettings s;
  s.max_reports = 2;
  make(s);
  award_and_start(offer("M1"));
  auto t = only<act::Timer>(book->on_ended("M1", true, FailureReason::failure, {}, 1.0, 1.0));
  book->on_timer(t, t.at);
  book->on_timer(t, t.at);
  const auto out = book->on_timer(t, t.at);
  EXPECT_NE(only<act::Note>(out).text.find("giving up"), std::string::npos);
  EXPECT_FALSE(book->owes("M1", 1));
}

TEST_F(RobotBookTest, AMutedRobotOnlyPostponesItsReports) {
  award_and_start(offer("M1"));
  const auto t = only<act::Timer>(book->on_ended("M1", false, FailureReason::stuck, "stuck", 1.0, 1.0));
  const auto out = book->postpone(t, 4.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(only<act::Timer>(out).at, 4.0 + settings.report_period);
}

TEST_F(RobotBookTest, AQueryIsAnsweredWithHowTheMissionStands) {
  EXPECT_EQ(only<act::SendState>(book->on_query("M1", 1, "Owner")).state, ExecutorState::unknown);
  book->on_award(offer("M1"), 1, "Owner", 0.0);
  EXPECT_EQ(only<act::SendState>(book->on_query("M1", 1, "Owner")).state, ExecutorState::reserved);
  book->on_start("M1", 1, 0.0, 0.0);
  EXPECT_EQ(only<act::SendState>(book->on_query("M1", 1, "Owner")).state, ExecutorState::running);
  book->on_ended("M1", true, FailureReason::failure, {}, 9.0, 9.0);
  const auto s = only<act::SendState>(book->on_query("M1", 1, "Owner2"));
  EXPECT_EQ(s.state, ExecutorState::succeeded);
  EXPECT_EQ(s.owner, "Owner2") << "answered to whoever asks";
  EXPECT_DOUBLE_EQ(s.execution_time, 9.0);
}

// -- cancel --

TEST_F(RobotBookTest, ACancelledReservationFreesTheRobot) {
  book->on_award(offer("M1"), 1, "Owner", 0.0);
  EXPECT_EQ(only<act::StatusChanged>(book->on_cancel("M1", 1, FailureReason::cancelled, 1.0)).status,
            RobotStatus::available);
  EXPECT_TRUE(book->can_take_work());
}

TEST_F(RobotBookTest, ACancelledRunningMissionIsAbortedAndNotReported) {
  award_and_start(offer("M1"));
  EXPECT_EQ(only<act::Abort>(book->on_cancel("M1", 1, FailureReason::cancelled, 1.0)).mission, "M1");
  const auto out = book->on_ended("M1", false, FailureReason::cancelled, "stopped", 1.0, 1.0);
  EXPECT_FALSE(has<act::SendFailure>(out));
  EXPECT_FALSE(book->owes("M1", 1));
}

TEST_F(RobotBookTest, ACancelOfAnotherAuctionChangesNothing) {
  award_and_start(offer("M1"), 2);
  EXPECT_TRUE(book->on_cancel("M1", 1, FailureReason::cancelled, 1.0).empty());
}

// -- battery and charging --

TEST_F(RobotBookTest, GoingLowMidMissionGivesItBackAndRunsTheChargingSequence) {
  award_and_start(offer("M1"));
  auto out = book->on_battery(29.0, true, 2.0);
  EXPECT_EQ(only<act::Abort>(out).reason, FailureReason::low_battery);
  out = book->on_charge_needed({"R1#1", "S/Spot1", {5, 5, 0}}, 29.0, "low", 2.1);
  EXPECT_FALSE(has<act::Execute>(out)) << "the mission is stopping first";
  out = book->on_ended("M1", false, FailureReason::low_battery, "battery 29.00 %", 2.2, 2.2);
  EXPECT_EQ(only<act::SendFailure>(out).reason, FailureReason::low_battery);
  const auto e = only<act::Execute>(out);
  EXPECT_TRUE(e.charging);
  EXPECT_EQ(e.offer.task, "lowBattery");
  EXPECT_EQ(e.ticket.request, "R1#1");
  EXPECT_EQ(all<act::StatusChanged>(out).back().status, RobotStatus::charging);
  // the spot reports the end: the executor hears it
  EXPECT_TRUE(only<act::ChargingDone>(book->on_charge_complete("R1#1", true, {})).full);
  EXPECT_TRUE(book->on_charge_complete("R1#9", true, {}).empty());
}

TEST_F(RobotBookTest, ADockedChargingSequenceTellsTheBatteryManager) {
  book->on_charge_needed({"R1#1", "S/Spot1", {5, 5, 0}}, 29.0, "low", 0.0);
  EXPECT_EQ(only<act::Docked>(book->on_progress("R1#1", 0.0, true, 5.0)).request, "R1#1");
}

TEST_F(RobotBookTest, ASpotGivenUpEndsTheChargingSequence) {
  book->on_charge_needed({"R1#1", "S/Spot1", {5, 5, 0}}, 29.0, "low", 0.0);
  EXPECT_FALSE(only<act::ChargingDone>(book->on_charge_finished("R1#1", false, 40.0, 9.0)).full);
  const auto out = book->on_ended("R1#1", false, FailureReason::failure, "charging ended early", 9.0, 9.0);
  EXPECT_EQ(only<act::CancelCharge>(out).request, "R1#1");
  EXPECT_FALSE(has<act::SendFailure>(out)) << "its own job has no owner";
}

TEST_F(RobotBookTest, AnEmptyBatteryTakesTheRobotOutOfServiceAndGivesBackWhatItRuns) {
  award_and_start(offer("M1"));
  const auto out = book->on_battery(0.0, false, 3.0);
  EXPECT_EQ(only<act::Abort>(out).reason, FailureReason::battery_depleted);
  EXPECT_EQ(only<act::StatusChanged>(out).status, RobotStatus::failure);
  EXPECT_EQ(only<act::SendRefusal>(call(offer("M2"))).kind, RefusalKind::busy);
  EXPECT_TRUE(has<act::CancelCharge>(book->on_charge_needed({"R1#1", "S/Spot1", {}}, 0.0, "low", 3.0)));
}

TEST_F(RobotBookTest, AnIdleRobotShortOfBatteryForWorkChargesBetweenMissions) {
  RobotBookSettings s;
  s.bid.finish_above_low = true;
  s.bid.low_battery = 30.0;
  make(s, 33.0);
  auto out = call(offer("M1", {20, 0, 0}));  // 8.9 % would leave it at 24.1 %
  EXPECT_EQ(only<act::SendRefusal>(out).kind, RefusalKind::battery);
  const auto t = only<act::Timer>(out);
  EXPECT_EQ(t.kind, act::TimerKind::shortage);
  EXPECT_DOUBLE_EQ(t.at, s.shortage_wait);
  const auto m = only<act::MissionEnergy>(book->on_timer(t, t.at));
  EXPECT_NEAR(m.wanted, 20 * 0.39683 + 1.0, 1e-9);
}

// -- emergency, direct tasks, executor restarts --

TEST_F(RobotBookTest, AnEmergencyPreemptsTheRunningMission) {
  award_and_start(offer("M1"));
  auto out = book->on_emergency(offer("E1"), 1, "Owner", 1.0);
  EXPECT_EQ(only<act::Abort>(out).reason, FailureReason::preempted);
  out = book->on_ended("M1", false, FailureReason::preempted, "pre-empted", 1.0, 1.0);
  EXPECT_EQ(only<act::SendFailure>(out).mission, "M1");
  EXPECT_EQ(only<act::Execute>(out).offer.mission, "E1");
}

TEST_F(RobotBookTest, ADirectTaskIsAnsweredThenRun) {
  const auto out = book->on_add_task(7, offer("T1"), 1, "Owner", 0.0);
  const auto a = only<act::AnswerTask>(out);
  EXPECT_EQ(a.token, 7u);
  EXPECT_TRUE(a.accepted);
  EXPECT_EQ(only<act::Execute>(out).offer.mission, "T1");
  EXPECT_FALSE(only<act::AnswerTask>(book->on_add_task(8, offer("T2"), 1, "Owner", 0.0)).accepted);
}

TEST_F(RobotBookTest, ARestartedExecutorFailsTheMissionItRan) {
  award_and_start(offer("M1"));
  const auto f = only<act::SendFailure>(book->on_executor_restarted("killed", 2.0));
  EXPECT_EQ(f.reason, FailureReason::failure);
  EXPECT_EQ(f.detail, "executor crashed: killed");
  EXPECT_TRUE(book->on_executor_restarted("killed", 3.0).empty()) << "nothing runs any more";
}

// -- the queue --

TEST_F(RobotBookTest, WithAQueueItBidsWhileItWorksAndRunsWhatItHoldsInOrder) {
  RobotBookSettings s;
  s.queue = 3;
  make(s);
  award_and_start(offer("M1"));
  const auto p = only<act::SendProposal>(call(offer("M2", {10, 10, 0})));
  EXPECT_GT(p.wait, 0.0) << "it can begin once M1 is done";
  book->on_award(offer("M2", {10, 10, 0}), 1, "Owner", 0.0);
  auto out = book->on_start("M2", 1, 100.0, 0.0);
  EXPECT_FALSE(has<act::Execute>(out)) << "queued behind M1";
  EXPECT_EQ(only<act::Journal>(out).record.kind, WorkRecord::Kind::running);
  out = book->on_ended("M1", true, FailureReason::failure, {}, 11.0, 11.0);
  EXPECT_EQ(only<act::Execute>(out).offer.mission, "M2");
  for (const auto& j : all<act::Journal>(out))
    EXPECT_FALSE(j.record.mission == "M2" && j.record.kind == WorkRecord::Kind::running) << "journaled when queued";
}

TEST_F(RobotBookTest, AQueuedMissionThatCannotBeginInTimeIsATimeout) {
  RobotBookSettings s;
  s.queue = 3;
  make(s);
  award_and_start(offer("M1"));
  book->on_award(offer("M2"), 1, "Owner", 0.0);
  book->on_start("M2", 1, 5.0, 0.0);
  const auto out = book->on_ended("M1", true, FailureReason::failure, {}, 11.0, 11.0);
  const auto fs = all<act::SendFailure>(out);
  ASSERT_EQ(fs.size(), 1u);
  EXPECT_EQ(fs[0].mission, "M2");
  EXPECT_EQ(fs[0].reason, FailureReason::timeout);
  EXPECT_FALSE(has<act::Execute>(out));
}

// -- recovery --

TEST_F(RobotBookTest, ARestartedAgentReportsWhatItLostAndRepeatsWhatWasNotAcknowledged) {
  const std::vector<WorkRecord> journal{
    {WorkRecord::Kind::running, "M1", 1, "Owner"},
    {WorkRecord::Kind::ended, "M1", 1, "Owner", true, FailureReason::failure, {}, 10.0},
    {WorkRecord::Kind::running, "M2", 3, "Owner"},
    {WorkRecord::Kind::running, "M3", 1, "Owner"},
    {WorkRecord::Kind::ended, "M3", 1, "Owner", true, FailureReason::failure, {}, 5.0},
    {WorkRecord::Kind::acknowledged, "M3", 1, "Owner"},
  };
  const auto out = book->recover(journal, 20.0);
  const auto j = only<act::Journal>(out);
  EXPECT_EQ(j.record.mission, "M2");
  EXPECT_EQ(j.record.reason, FailureReason::restarted);
  const auto lookups = all<act::FindOwner>(out);
  ASSERT_EQ(lookups.size(), 2u);
  EXPECT_TRUE(book->owes("M1", 1));
  EXPECT_TRUE(book->owes("M2", 3));
  EXPECT_FALSE(book->owes("M3", 1));
}

} // namespace

// -- repeated and lost messages --

namespace {

TEST_F(RobotBookTest, AnAwardRepeatedAfterTheStartChangesNothing) {
  award_and_start(offer("M1"));
  EXPECT_TRUE(book->on_award(offer("M1"), 1, "Owner", 1.0).empty());
  book->on_ended("M1", true, FailureReason::failure, {}, 11.0, 11.0);
  EXPECT_TRUE(book->on_award(offer("M1"), 1, "Owner", 12.0).empty()) << "done, the outcome on its way";
}

TEST_F(RobotBookTest, AStartRepeatedWhileQueuedChangesNothing) {
  RobotBookSettings s;
  s.queue = 3;
  make(s);
  award_and_start(offer("M1"));
  book->on_award(offer("M2"), 1, "Owner", 0.0);
  book->on_start("M2", 1, 100.0, 0.0);
  EXPECT_TRUE(book->on_start("M2", 1, 100.0, 0.5).empty());
}

TEST_F(RobotBookTest, ALapsedReservationIsReportedToTheOwnerAsNoStart) {
  const auto t = only<act::Timer>(book->on_award(offer("M1"), 1, "Owner", 0.0));
  const auto out = book->on_timer(t, t.at);
  const auto f = only<act::SendFailure>(out);
  EXPECT_EQ(f.owner, "Owner");
  EXPECT_EQ(f.reason, FailureReason::no_start);
  EXPECT_EQ(only<act::Lapsed>(out).mission, "M1");
  EXPECT_TRUE(book->owes("M1", 1)) << "repeated until acknowledged";
  RobotBookSettings silent;
  silent.sabotage_gives_up_silently = true;
  make(silent);
  const auto t2 = only<act::Timer>(book->on_award(offer("M1"), 1, "Owner", 0.0));
  EXPECT_FALSE(has<act::SendFailure>(book->on_timer(t2, t2.at))) << "the broken variant says nothing";
}

// -- drones --

RobotModel clover_with_charging() {
  RobotModel m = fixtures::clover();
  AtomicTaskSpec charge;
  charge.name = "chargeBattery";
  charge.action = ActionKind::charge;
  fixtures::add(m, charge);
  fixtures::add_task(m, "lowBattery", {"arm", "takeOff", "goTo", "land", "disarm", "chargeBattery", "arm", "takeOff",
                                       "goToBasis", "land", "disarm"});
  m.tasks["emergencyLanding"] = DecompositionSpec{"emergencyLanding", {"land"}, true};
  return m;
}

struct DroneBookTest : ::testing::Test {
  RobotBookSettings settings;
  std::unique_ptr<RobotBook> book;
  const Goal base{"base", {0, 0, 0}};
  const Goal far_spot{"S/Spot2", {200, 0, 0}};

  void make(double battery, bool airborne, RobotBookSettings s = {}) {
    settings = s;
    RobotView v;
    v.battery = battery;
    v.airborne = airborne;
    v.position = {20, 0, 1.5};
    book = std::make_unique<RobotBook>(
      RobotSelf{"H", std::make_shared<RobotModel>(clover_with_charging()), base.position, std::make_shared<TestOracle>(),
                {base, far_spot}},
      settings, v);
  }
};

TEST_F(DroneBookTest, AnAirborneDroneWithNothingToFlyLandsAtTheNearestPlaceInReach) {
  make(60.0, true);
  const auto out = book->on_motion({20, 0, 1.5}, 0.0, true, 1.0);
  const auto e = only<act::Execute>(out);
  EXPECT_EQ(e.offer.task, land_at_task);
  ASSERT_EQ(e.offer.goals.size(), 1u);
  EXPECT_EQ(e.offer.goals[0].name, "base");
  EXPECT_FALSE(book->can_take_work()) << "it takes no work while it comes down";
  // Landed: available again.
  const auto done = book->on_ended(e.offer.mission, true, FailureReason::failure, {}, 30.0, 31.0, false);
  EXPECT_EQ(only<act::StatusChanged>(done).status, RobotStatus::available);
  EXPECT_TRUE(book->on_motion({0, 0, 0}, 0.0, false, 31.0).size() == 1) << "on the ground: it only publishes";
}

TEST_F(DroneBookTest, AMissionThatEndsInTheAirIsFollowedByALanding) {
  make(60.0, false);
  book->on_award(offer("M1", {5, 0, 0}, 300, "checkPosition"), 1, "Owner", 0.0);
  book->on_start("M1", 1, 0.0, 0.0);
  book->on_motion({5, 0, 1.5}, 0.0, true, 5.0);
  const auto out = book->on_ended("M1", false, FailureReason::stuck, "stuck", 5.0, 5.0);
  EXPECT_EQ(only<act::SendFailure>(out).reason, FailureReason::stuck);
  EXPECT_EQ(only<act::Execute>(out).offer.task, land_at_task);
}

TEST_F(DroneBookTest, WithNoLandingPlaceInReachItLandsWhereItIs) {
  make(1.0, true);
  const auto out = book->on_motion({20, 0, 1.5}, 0.0, true, 1.0);
  EXPECT_EQ(only<act::Execute>(out).offer.task, "emergencyLanding");
  EXPECT_LT(only<act::OutOfReach>(out).battery, only<act::OutOfReach>(out).needed);
}

TEST_F(DroneBookTest, AFailedLandingIsTriedAgainAfterARetryDelay) {
  make(60.0, true);
  const auto e = only<act::Execute>(book->on_motion({20, 0, 1.5}, 0.0, true, 1.0));
  const auto out = book->on_ended(e.offer.mission, false, FailureReason::stuck, "stalled", 20.0, 21.0);
  EXPECT_FALSE(has<act::Execute>(out)) << "not at once";
  const auto t = only<act::Timer>(out);
  EXPECT_EQ(t.kind, act::TimerKind::landing);
  EXPECT_DOUBLE_EQ(t.at, 21.0 + settings.landing_retry);
  EXPECT_EQ(only<act::Execute>(book->on_timer(t, t.at)).offer.task, land_at_task);
}

TEST_F(DroneBookTest, AChargingSpotOutOfReachIsGivenUpAndTheDroneLandsInstead) {
  make(20.0, true);
  const auto e = only<act::Execute>(book->on_motion({20, 0, 1.5}, 0.0, true, 1.0));
  const auto out = book->on_charge_needed({"H#1", far_spot.name, far_spot.position}, 20.0, "low", 2.0);
  EXPECT_EQ(only<act::CancelCharge>(out).request, "H#1");
  EXPECT_FALSE(has<act::Abort>(out)) << "it is landing already";
  EXPECT_NE(e.offer.task, "lowBattery");
  // On the ground, a spot out of reach is given up too, and it stays where it is.
  make(20.0, false);
  const auto ground = book->on_charge_needed({"H#2", far_spot.name, far_spot.position}, 20.0, "low", 2.0);
  EXPECT_TRUE(has<act::CancelCharge>(ground));
  EXPECT_TRUE(has<act::OutOfReach>(ground));
  EXPECT_FALSE(has<act::Execute>(ground));
}

TEST_F(DroneBookTest, ASpotInReachIsFlownToFromTheAirSkippingTheTakeOff) {
  make(60.0, true);
  book->on_motion({20, 0, 1.5}, 0.0, true, 1.0);  // landing at the base
  auto out = book->on_charge_needed({"H#1", base.name, base.position}, 60.0, "low", 2.0);
  const auto landing = only<act::Abort>(out);
  out = book->on_ended(landing.mission, false, FailureReason::low_battery, "going to charge", 2.0, 2.0);
  const auto e = only<act::Execute>(out);
  EXPECT_TRUE(e.charging);
  EXPECT_TRUE(e.from.airborne);
}

TEST_F(DroneBookTest, AnEmptyBatteryInTheAirIsAnEmergencyLanding) {
  make(30.0, true);
  book->on_motion({20, 0, 1.5}, 0.0, true, 1.0);  // landing
  const auto out = book->on_battery(0.0, false, 5.0);
  EXPECT_FALSE(has<act::Abort>(out)) << "it is coming down already";
  EXPECT_EQ(all<act::StatusChanged>(out).back().status, RobotStatus::failure);
  make(30.0, true, [] {
    RobotBookSettings s;
    s.sabotage_stays_airborne = true;
    return s;
  }());
  EXPECT_FALSE(has<act::Execute>(book->on_motion({20, 0, 1.5}, 0.0, true, 1.0))) << "the broken variant hovers";
}

} // namespace
