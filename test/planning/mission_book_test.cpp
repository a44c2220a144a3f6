// The owner's book, transition by transition against the state diagram in
// planning/mission_book.hpp (and protocols/contract_net.hpp): what each event
// does, which timers it arms, which facts it records, and how a restored book
// resumes.

#include "planning/mission_book.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace hemuro::planning;
using ::testing::ElementsAre;

namespace {

MissionSpec spec(std::string id, double deadline = 50.0, double at = 0.0) {
  MissionSpec s;
  s.offer.mission = std::move(id);
  s.offer.task = "inspectPlace";
  s.offer.goals = {{"B", {10, 0, 0}}};
  s.offer.deadline = deadline;
  s.offer_at = at;
  return s;
}

template <class T>
std::vector<T> all(const Actions& actions) {
  std::vector<T> out;
  for (const auto& a : actions)
    if (auto* x = std::get_if<T>(&a)) out.push_back(*x);
  return out;
}

template <class T>
T only(const Actions& actions) {
  auto xs = all<T>(actions);
  EXPECT_EQ(xs.size(), 1u) << "expected exactly one action of this kind";
  return xs.empty() ? T{} : xs.front();
}

std::vector<BookFact::Kind> facts(const Actions& actions) {
  std::vector<BookFact::Kind> out;
  for (const auto& r : all<Record>(actions)) out.push_back(r.fact.kind);
  return out;
}

std::vector<TimerKind> timers(const Actions& actions) {
  std::vector<TimerKind> out;
  for (const auto& t : all<Timer>(actions)) out.push_back(t.kind);
  return out;
}

Timer announce_at(double t) { return Timer{TimerKind::announce, t, {}, 0, 0}; }

Candidate robot(std::string name, Category c = Category::ugv, std::string model = "fake") {
  return {std::move(name), c, std::move(model)};
}

struct BookTest : ::testing::Test {
  BookSettings settings;
  std::shared_ptr<const Allocator> allocator = make_allocator("contract_net");
  MissionBook book{"Owner", settings, allocator};
  std::vector<BookFact> journal;

  Actions keep(Actions actions) {
    for (const auto& r : all<Record>(actions)) journal.push_back(r.fact);
    return actions;
  }
  Actions submit(const MissionSpec& s, double now = 0.0) {
    auto r = book.submit(s, now);
    EXPECT_TRUE(std::holds_alternative<Actions>(r));
    return keep(std::get<Actions>(r));
  }
  // Submits M1 and brings it to the point where its bids are in (round 1, auction 1).
  void announce_with_bids(std::vector<std::pair<std::string, double>> bids, MissionSpec s = spec("M1")) {
    submit(s);
    keep(book.on_timer(announce_at(0.0), 0.0));
    std::vector<Candidate> robots;
    for (const auto& [name, price] : bids) robots.push_back(robot(name));
    robots.push_back(robot("Silent"));
    keep(book.on_candidates(1, robots, 0.0));
    for (const auto& [name, price] : bids) keep(book.on_proposal({s.offer.mission, 1, name, price, 1.0, 1.0}, 0.1));
  }
  Actions close(double now = 5.0, std::uint64_t round = 1) {
    return keep(book.on_timer(Timer{TimerKind::close_round, now, {}, 0, round}, now));
  }
  Phase phase(const std::string& id = "M1") { return book.status(id)->phase; }
};

} // namespace

TEST_F(BookTest, SubmittingRecordsTheMissionAndArmsItsOfferTime) {
  const auto out = submit(spec("M1", 50.0, 3.0));
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::submitted));
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::announce);
  EXPECT_DOUBLE_EQ(t.at, 3.0);
  EXPECT_EQ(phase(), Phase::waiting);
  auto again = book.submit(spec("M1"), 0.0);
  ASSERT_TRUE(std::holds_alternative<std::string>(again)) << "an id is booked once";
  EXPECT_THAT(std::get<std::string>(again), ::testing::HasSubstr("already booked"));
}

TEST_F(BookTest, MissionsDueTogetherShareOneRoundAndOneDirectoryQuery) {
  submit(spec("M1"));
  submit(spec("M2"));
  EXPECT_EQ(all<Timer>(submit(spec("M3", 50.0, 3.0))).size(), 1u);
  const auto out = book.on_timer(announce_at(0.0), 0.0);
  EXPECT_EQ(only<FindCandidates>(out).round, 1u);
  EXPECT_EQ(phase("M1"), Phase::announced);
  EXPECT_EQ(phase("M2"), Phase::announced);
  EXPECT_EQ(phase("M3"), Phase::waiting) << "offered at its own time";
}

TEST_F(BookTest, CallsGoToTheRobotsTheFiltersAdmitAndTheRoundClosesAfterTheBidWindow) {
  MissionSpec s = spec("M1");
  s.offer.categories = {Category::uav};
  submit(s);
  book.on_timer(announce_at(0.0), 0.0);
  const auto out = book.on_candidates(1, {robot("Ugv"), robot("Uav", Category::uav)}, 0.5);
  const auto call = only<SendCall>(out);
  EXPECT_THAT(call.robots, ElementsAre("Uav"));
  EXPECT_EQ(call.auction, 1u);
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::offered));
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::close_round);
  EXPECT_DOUBLE_EQ(t.at, 5.5) << "the window runs from when the calls went out";
}

TEST_F(BookTest, TheLowestBidIsAwardedWithAnAwardWindow) {
  announce_with_bids({{"A", 2.0}, {"B", 1.0}});
  const auto out = close();
  EXPECT_EQ(only<SendAward>(out).robot, "B");
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::awarded));
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::award_window);
  EXPECT_DOUBLE_EQ(t.at, 7.0);
  EXPECT_EQ(phase(), Phase::awarding);
}

TEST_F(BookTest, ALateProposalIsRejected) {
  announce_with_bids({{"A", 1.0}});
  close();
  const auto out = book.on_proposal({"M1", 1, "Late", 0.5, 1, 1}, 5.2);
  EXPECT_EQ(only<SendReject>(out).robot, "Late");
}

TEST_F(BookTest, ConfirmRecordsTheStartBeforeSendingItAndRejectsTheOthers) {
  announce_with_bids({{"A", 2.0}, {"B", 1.0}});
  close();
  const auto out = keep(book.on_confirm("M1", 1, "B", 12.0, 5.1));
  // Order matters: the start is journaled (and synced) before the robot is told.
  std::size_t record = out.size(), send = out.size();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (auto* r = std::get_if<Record>(&out[i]); r && r->fact.kind == BookFact::Kind::started) record = i;
    if (std::holds_alternative<SendStart>(out[i])) send = i;
  }
  ASSERT_LT(record, out.size());
  EXPECT_LT(record, send);
  EXPECT_TRUE(journal.back().must_sync());
  EXPECT_EQ(only<SendReject>(out).robot, "A");
  EXPECT_EQ(only<Watch>(out).robot, "B");
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::watchdog);
  EXPECT_DOUBLE_EQ(t.at, 5.1 + 50.0 + 10.0);
  EXPECT_EQ(phase(), Phase::executing);
}

TEST_F(BookTest, AConfirmFromAnyoneButTheCurrentCandidateIsCancelled) {
  announce_with_bids({{"A", 2.0}, {"B", 1.0}});
  close();
  const auto out = book.on_confirm("M1", 1, "A", 1.0, 5.1);
  EXPECT_EQ(only<SendCancel>(out).robot, "A");
  EXPECT_EQ(phase(), Phase::awarding);
}

TEST_F(BookTest, ARefusalOrASilentWinnerPassesTheAwardToTheNextBid) {
  announce_with_bids({{"A", 1.0}, {"B", 2.0}, {"C", 3.0}});
  close();
  EXPECT_EQ(only<SendAward>(book.on_refusal("M1", 1, "A", "busy", 5.5)).robot, "B");
  EXPECT_TRUE(book.on_timer(Timer{TimerKind::award_window, 7.0, "M1", 1, 0}, 7.0).empty())
    << "A's award window is over: its timer is stale";
  EXPECT_EQ(only<SendAward>(book.on_timer(Timer{TimerKind::award_window, 7.5, "M1", 1, 1}, 7.5)).robot, "C");
}

TEST_F(BookTest, NoBidderLeftMeansWaitingForTheReofferInterval) {
  announce_with_bids({{"A", 1.0}});
  close();
  const auto out = book.on_refusal("M1", 1, "A", "busy", 5.5);
  EXPECT_EQ(phase(), Phase::waiting);
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::announce);
  EXPECT_DOUBLE_EQ(t.at, 10.5);
  const auto again = book.on_timer(t, 10.5);
  EXPECT_EQ(only<FindCandidates>(again).round, 2u);
  EXPECT_EQ(book.status("M1")->auction, 2u) << "each offer is a new auction";
}

TEST_F(BookTest, NoBidsAtAllSaysSoAndOffersAgain) {
  announce_with_bids({});
  const auto out = close();
  EXPECT_EQ(phase(), Phase::waiting);
  ASSERT_FALSE(all<Note>(out).empty());
  EXPECT_THAT(all<Note>(out).front().text, ::testing::HasSubstr("No bids for mission M1"));
}

TEST_F(BookTest, BiddersGivenToOtherMissionsOfTheRoundAreNotCalledNoBids) {
  book = MissionBook{"Owner", settings, make_allocator("joint")};
  submit(spec("M1"));
  submit(spec("M2"));
  book.on_timer(announce_at(0.0), 0.0);
  book.on_candidates(1, {robot("A")}, 0.0);
  book.on_proposal({"M1", 1, "A", 1.0, 1, 1}, 0.1);
  book.on_proposal({"M2", 1, "A", 2.0, 1, 1}, 0.1);
  const auto out = close();
  EXPECT_EQ(only<SendAward>(out).mission, "M1");
  std::string notes;
  for (const auto& n : all<Note>(out)) notes += n.text + "\n";
  EXPECT_THAT(notes, ::testing::HasSubstr("M2: its 1 bidder(s) were given other missions of the round"));
  EXPECT_THAT(notes, ::testing::Not(::testing::HasSubstr("No bids for mission M2")));
}

struct Executing : BookTest {
  void SetUp() override {
    announce_with_bids({{"A", 1.0}, {"B", 2.0}});
    close();
    keep(book.on_confirm("M1", 1, "A", 10.0, 5.0));
  }
};

TEST_F(Executing, InformDoneCompletesOnceAndIsAcknowledgedEveryTime) {
  const auto out = keep(book.on_done("M1", 1, "A", 20.0, 25.0));
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::completed));
  EXPECT_EQ(only<SendAck>(out).robot, "A");
  EXPECT_EQ(only<Unwatch>(out).robot, "A");
  EXPECT_EQ(phase(), Phase::completed);
  const auto repeated = book.on_done("M1", 1, "A", 20.0, 30.0);
  EXPECT_TRUE(facts(repeated).empty()) << "a repeated report books nothing";
  EXPECT_EQ(only<SendAck>(repeated).robot, "A") << "but is acknowledged, so the robot stops repeating it";
}

TEST_F(Executing, AFailureIsAReallocationOfferedAgainAtOnce) {
  const auto out = book.on_failure("M1", 1, "A", FailureReason::low_battery, "battery 29 %", 20.0);
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::reallocated));
  EXPECT_EQ(only<SendAck>(out).robot, "A");
  EXPECT_EQ(phase(), Phase::waiting);
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::announce);
  EXPECT_DOUBLE_EQ(t.at, 20.0);
  EXPECT_EQ(book.status("M1")->reallocations, 1);
}

TEST_F(Executing, AFailureOfAnEarlierAuctionIsStale) {
  const auto out = book.on_failure("M1", 7, "A", FailureReason::failure, "", 20.0);
  EXPECT_TRUE(facts(out).empty());
  EXPECT_EQ(phase(), Phase::executing);
}

TEST_F(Executing, TheWatchdogWithdrawsASilentExecutor) {
  const auto out = book.on_timer(Timer{TimerKind::watchdog, 65.0, "M1", 1, 0}, 65.0);
  const auto cancel = only<SendCancel>(out);
  EXPECT_EQ(cancel.robot, "A");
  EXPECT_EQ(cancel.reason, FailureReason::owner_timeout);
  EXPECT_EQ(phase(), Phase::waiting);
}

TEST_F(Executing, AnExecutorGivenUpOnThatFinishesAfterAllCompletesTheMission) {
  book.on_timer(Timer{TimerKind::watchdog, 65.0, "M1", 1, 0}, 65.0);
  book.on_timer(announce_at(65.0), 65.0);
  book.on_candidates(2, {robot("B")}, 65.0);
  book.on_proposal({"M1", 2, "B", 1.0, 1, 1}, 65.1);
  close(70.0, 2);
  book.on_confirm("M1", 2, "B", 1.0, 70.5);
  const auto out = book.on_done("M1", 1, "A", 66.0, 71.0);
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::completed));
  EXPECT_EQ(only<SendCancel>(out).robot, "B") << "the second executor is told to stop";
  EXPECT_EQ(book.status("M1")->executor, "A");
}

TEST_F(Executing, AnExecutorGoingDownIsAReallocation) {
  const auto out = book.on_robot_down("A", "killed", 10.0);
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::reallocated));
  EXPECT_EQ(all<Record>(out).front().fact.reason, "executor_lost");
}

TEST_F(BookTest, TheRetryLimitFailsTheMission) {
  settings.max_reallocations = 1;
  book = MissionBook{"Owner", settings, allocator};
  announce_with_bids({{"A", 1.0}});
  close();
  book.on_confirm("M1", 1, "A", 1.0, 5.0);
  book.on_failure("M1", 1, "A", FailureReason::stuck, "", 10.0);
  book.on_timer(announce_at(10.0), 10.0);
  book.on_candidates(2, {robot("A")}, 10.0);
  book.on_proposal({"M1", 2, "A", 1.0, 1, 1}, 10.1);
  close(15.0, 2);
  book.on_confirm("M1", 2, "A", 1.0, 15.0);
  const auto out = book.on_failure("M1", 2, "A", FailureReason::stuck, "", 20.0);
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::reallocated, BookFact::Kind::failed));
  EXPECT_EQ(all<Record>(out).back().fact.reason, retry_limit);
  EXPECT_EQ(phase(), Phase::failed);
  EXPECT_EQ(book.open_count(), 0u);
}

TEST_F(BookTest, TheAbsoluteDeadlineEndsAMissionInAnyState) {
  MissionSpec s = spec("M1");
  s.expires_at = 30.0;
  const auto out = submit(s);
  EXPECT_THAT(timers(out), ElementsAre(TimerKind::expiry, TimerKind::announce));
  announce_with_bids({{"A", 1.0}}, spec("M2"));
  close();
  book.on_confirm("M2", 1, "A", 1.0, 5.0);
  const auto expiry = book.on_timer(Timer{TimerKind::expiry, 30.0, "M1", 0, 0}, 30.0);
  EXPECT_THAT(facts(expiry), ElementsAre(BookFact::Kind::failed));
  EXPECT_EQ(all<Record>(expiry).front().fact.reason, absolute_deadline);
  EXPECT_EQ(phase("M1"), Phase::failed);
}

TEST_F(BookTest, AMissionPastItsDeadlineIsNeverAwarded) {
  MissionSpec s = spec("M1");
  s.expires_at = 4.0;
  announce_with_bids({{"A", 1.0}}, s);
  const auto out = close(5.0);
  EXPECT_TRUE(all<SendAward>(out).empty());
  EXPECT_EQ(phase(), Phase::failed);
}

TEST_F(BookTest, CancellingTellsTheExecutorAndEndsTheMission) {
  announce_with_bids({{"A", 1.0}});
  close();
  book.on_confirm("M1", 1, "A", 1.0, 5.0);
  auto r = book.cancel("M1", "by the operator", 6.0);
  ASSERT_TRUE(std::holds_alternative<Actions>(r));
  const auto& out = std::get<Actions>(r);
  EXPECT_EQ(only<SendCancel>(out).robot, "A");
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::cancelled));
  EXPECT_EQ(phase(), Phase::cancelled);
  EXPECT_TRUE(std::holds_alternative<std::string>(book.cancel("M1", "again", 7.0)));
  EXPECT_TRUE(std::holds_alternative<std::string>(book.cancel("M9", "unknown", 7.0)));
}

TEST_F(BookTest, DirectAssignmentStartsOnAcceptanceAndFallsBackToAnAuction) {
  MissionSpec s = spec("M1");
  s.assign = "Thor";
  submit(s);
  const auto out = book.on_timer(announce_at(0.0), 0.0);
  const auto assign = only<SendAssign>(out);
  EXPECT_EQ(assign.robot, "Thor");
  EXPECT_FALSE(assign.emergency);
  const auto refused = book.on_assign_answer("M1", 1, false, "busy", 0.5);
  EXPECT_EQ(phase(), Phase::waiting);
  const auto auction = book.on_timer(only<Timer>(refused), 0.5);
  EXPECT_EQ(all<FindCandidates>(auction).size(), 1u) << "auctioned once the robot declined";

  MissionSpec e = spec("M2");
  e.assign = "Zeus";
  e.emergency = true;
  submit(e, 1.0);
  book.on_timer(announce_at(1.0), 1.0);
  const auto started = book.on_assign_answer("M2", 1, true, {}, 1.0);
  EXPECT_THAT(facts(started), ElementsAre(BookFact::Kind::started));
  EXPECT_EQ(phase("M2"), Phase::executing);
}

// -- restore --

TEST_F(BookTest, ARestoredBookOffersWhatWasInFlightAgainUnderANewAuction) {
  announce_with_bids({{"A", 1.0}});
  close();  // awarding, auction 1
  submit(spec("M2"));
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(journal, 6.0);
  EXPECT_EQ(restored.status("M1")->phase, Phase::waiting);
  EXPECT_EQ(restored.status("M2")->phase, Phase::waiting);
  const auto t = only<Timer>(out);
  EXPECT_EQ(t.kind, TimerKind::announce);
  EXPECT_DOUBLE_EQ(t.at, 6.0);
  restored.on_timer(t, 6.0);
  EXPECT_EQ(restored.status("M1")->auction, 2u) << "never the number of an auction the old book ran";
}

TEST_F(BookTest, ARestoredBookAsksTheExecutorAndResumesOrReallocates) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(journal, 20.0);
  EXPECT_EQ(restored.status("M1")->phase, Phase::executing);
  EXPECT_EQ(only<SendQuery>(out).robot, "A");
  EXPECT_EQ(only<Watch>(out).robot, "A");
  const auto watchdog = only<Timer>(out);
  EXPECT_DOUBLE_EQ(watchdog.at, 65.0) << "counted from the original start";

  auto running = restored;
  EXPECT_TRUE(facts(running.on_query_answer({"M1", 1, "A", ExecutorState::running}, 21.0)).empty());
  EXPECT_EQ(running.status("M1")->phase, Phase::executing);

  auto done = restored;
  const auto completed = done.on_query_answer({"M1", 1, "A", ExecutorState::succeeded, FailureReason::failure, 9.0}, 21.0);
  EXPECT_THAT(facts(completed), ElementsAre(BookFact::Kind::completed));

  auto lost = restored;
  const auto unknown = lost.on_query_answer({"M1", 1, "A", ExecutorState::unknown}, 21.0);
  EXPECT_THAT(facts(unknown), ElementsAre(BookFact::Kind::reallocated));
  EXPECT_EQ(lost.status("M1")->phase, Phase::waiting);
}

TEST_F(BookTest, EndedMissionsStayEndedAfterARestore) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  keep(book.on_done("M1", 1, "A", 3.0, 8.0));
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(journal, 20.0);
  EXPECT_EQ(restored.status("M1")->phase, Phase::completed);
  EXPECT_TRUE(all<Timer>(out).empty());
  EXPECT_EQ(restored.open_count(), 0u);
  EXPECT_EQ(only<SendAck>(restored.on_done("M1", 1, "A", 3.0, 21.0)).robot, "A")
    << "a report repeated to the restarted owner is acknowledged";
}

// -- restore after a damaged journal record --

namespace {

// The journal's facts with those at `lost` (indices) taken out, and the gaps they leave.
struct Damaged {
  std::vector<BookFact> facts;
  std::vector<JournalGap> gaps;
};

Damaged lose(const std::vector<BookFact>& journal, std::set<std::size_t> lost) {
  Damaged d;
  for (std::size_t i = 0; i < journal.size(); ++i) {
    if (!lost.count(i)) {
      d.facts.push_back(journal[i]);
      continue;
    }
    if (!d.gaps.empty() && d.gaps.back().after == d.facts.size()) d.gaps.back().last = i + 1;
    else d.gaps.push_back({d.facts.size(), i + 1, i + 1, "at byte 100"});
  }
  return d;
}

std::string notes(const Actions& actions) {
  std::string out;
  for (const auto& n : all<Note>(actions)) out += n.text + "\n";
  return out;
}

std::size_t index_of(const std::vector<BookFact>& journal, BookFact::Kind kind, const std::string& mission) {
  for (std::size_t i = 0; i < journal.size(); ++i)
    if (journal[i].kind == kind && journal[i].mission == mission) return i;
  ADD_FAILURE() << "no such fact";
  return 0;
}

} // namespace

TEST_F(BookTest, ALostStartIsAskedOfTheRobotTheAwardNamedNotOfferedAgain) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));  // the started fact is the last one
  const auto d = lose(journal, {index_of(journal, BookFact::Kind::started, "M1")});
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(d.facts, 20.0, d.gaps, {});
  EXPECT_TRUE(all<SendCall>(out).empty());
  EXPECT_TRUE(all<FindCandidates>(out).empty()) << "a mission that may run is not offered again";
  EXPECT_EQ(only<SendQuery>(out).robot, "A");
  EXPECT_THAT(facts(out), ElementsAre(BookFact::Kind::in_doubt));
  EXPECT_EQ(restored.status("M1")->phase, Phase::executing);
  EXPECT_THAT(notes(out), ::testing::HasSubstr("record " + std::to_string(journal.size()) +
                                               " at byte 100 damaged: missions M1 may have advanced; asking their executors"));

  auto running = restored;
  EXPECT_TRUE(facts(running.on_query_answer({"M1", 1, "A", ExecutorState::running}, 21.0)).empty());
  EXPECT_EQ(running.status("M1")->phase, Phase::executing);
  EXPECT_THAT(facts(running.on_done("M1", 1, "A", 3.0, 30.0)), ElementsAre(BookFact::Kind::completed));

  auto never = restored;
  EXPECT_THAT(facts(never.on_query_answer({"M1", 1, "A", ExecutorState::unknown}, 21.0)),
              ElementsAre(BookFact::Kind::reallocated));
  EXPECT_EQ(never.status("M1")->phase, Phase::waiting) << "the robot never had it: offered again";
}

TEST_F(BookTest, TheDoubtIsJournaledSoThatASecondRestartAsksAgain) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  const auto d = lose(journal, {index_of(journal, BookFact::Kind::started, "M1")});
  MissionBook restored{"Owner", settings, allocator};
  std::vector<BookFact> recovered = d.facts;  // what the recovered journal holds, and what the restore adds
  for (const auto& r : all<Record>(restored.restore(d.facts, 20.0, d.gaps, {}))) recovered.push_back(r.fact);
  MissionBook again{"Owner", settings, allocator};
  const auto out = again.restore(recovered, 25.0);
  EXPECT_EQ(only<SendQuery>(out).robot, "A");
  EXPECT_TRUE(all<FindCandidates>(out).empty());
}

TEST_F(BookTest, ALostCompletionIsAskedOfTheExecutorAndKeptOnceInTheHistory) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  keep(book.on_done("M1", 1, "A", 3.0, 8.0));
  const auto d = lose(journal, {index_of(journal, BookFact::Kind::completed, "M1")});
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(d.facts, 20.0, d.gaps, {});
  EXPECT_EQ(only<SendQuery>(out).robot, "A");
  const auto answer = restored.on_query_answer({"M1", 1, "A", ExecutorState::succeeded, FailureReason::failure, 3.0}, 21.0);
  const auto record = only<Record>(answer);
  EXPECT_EQ(record.fact.kind, BookFact::Kind::completed);
  EXPECT_TRUE(record.again) << "the completion was traced when it happened: the history keeps it once";
  EXPECT_EQ(restored.status("M1")->phase, Phase::completed);
}

TEST_F(BookTest, AMissionWithoutAnExecutorAtTheGapIsOfferedAgainAndNamed) {
  submit(spec("M1"));
  keep(book.on_timer(announce_at(0.0), 0.0));
  keep(book.on_candidates(1, {robot("A")}, 0.0));  // announced: offered is its last fact
  submit(spec("M2"));
  const auto lost = lose(journal, {index_of(journal, BookFact::Kind::offered, "M1")});
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(lost.facts, 6.0, lost.gaps, {});
  EXPECT_EQ(restored.status("M1")->phase, Phase::waiting);
  EXPECT_TRUE(all<SendQuery>(out).empty());
  EXPECT_THAT(notes(out), ::testing::HasSubstr("missions M1 may have advanced but had no executor yet"));
}

TEST_F(BookTest, AMissionWithRecordsAfterTheGapIsNotInDoubt) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  const auto d = lose(journal, {index_of(journal, BookFact::Kind::awarded, "M1")});
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(d.facts, 20.0, d.gaps, {});
  const auto recorded = facts(out);
  EXPECT_TRUE(std::find(recorded.begin(), recorded.end(), BookFact::Kind::in_doubt) == recorded.end());
  EXPECT_EQ(only<SendQuery>(out).robot, "A") << "executing: asked, as after any restart";
  EXPECT_THAT(notes(out), ::testing::HasSubstr("every mission open then has later records"));
}

TEST_F(BookTest, ALostSubmissionTakesTheScenariosSpecAndIsJournaledAgain) {
  announce_with_bids({{"A", 1.0}});
  close();
  keep(book.on_confirm("M1", 1, "A", 1.0, 5.0));
  const auto d = lose(journal, {0});  // M1's submission: the first record
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(d.facts, 20.0, d.gaps, {spec("M1")});
  ASSERT_TRUE(restored.status("M1"));
  EXPECT_EQ(restored.status("M1")->phase, Phase::executing) << "its later facts count";
  EXPECT_EQ(restored.spec("M1")->offer.task, "inspectPlace");
  EXPECT_EQ(only<SendQuery>(out).robot, "A");
  bool resubmitted = false;
  for (const auto& r : all<Record>(out)) resubmitted |= r.fact.kind == BookFact::Kind::submitted && r.again;
  EXPECT_TRUE(resubmitted) << "the recovered journal holds its submission again (traced once)";
}

TEST_F(BookTest, ALostSubmissionThatNobodyDeclaresFailsAsDamaged) {
  announce_with_bids({{"A", 1.0}});
  close();
  const auto d = lose(journal, {0});
  MissionBook restored{"Owner", settings, allocator};
  const auto out = restored.restore(d.facts, 20.0, d.gaps, {});
  EXPECT_EQ(restored.status("M1")->phase, Phase::failed);
  EXPECT_EQ(restored.status("M1")->end_reason, journal_damaged);
  EXPECT_TRUE(all<FindCandidates>(out).empty());
}

// -- facts as text --

TEST(BookFacts, EveryFactSurvivesItsTextForm) {
  BookFact f;
  f.kind = BookFact::Kind::submitted;
  f.time = 1.0 / 3.0;
  f.mission = "M\t01";
  f.auction = 4;
  f.robot = "Thor\\";
  f.reason = "low\nbattery";
  f.detail = "";
  f.value = -2.5e-300;
  f.spec = spec("M\t01");
  f.spec.offer.goals.push_back({"", {1e9, -3, 0.125}});
  f.spec.offer.categories = {Category::uav, Category::ugv};
  f.spec.offer.models = {"p3dx", "rosbot 2"};
  f.spec.assign = "Zeus";
  f.spec.emergency = true;
  f.spec.expires_at = 99.5;
  const auto back = decode(encode(f));
  ASSERT_TRUE(std::holds_alternative<BookFact>(back)) << std::get<std::string>(back);
  const auto& g = std::get<BookFact>(back);
  EXPECT_EQ(g.kind, f.kind);
  EXPECT_EQ(g.time, f.time);
  EXPECT_EQ(g.mission, f.mission);
  EXPECT_EQ(g.robot, f.robot);
  EXPECT_EQ(g.reason, f.reason);
  EXPECT_EQ(g.value, f.value);
  EXPECT_EQ(g.spec.offer.goals.size(), 2u);
  EXPECT_EQ(g.spec.offer.goals[1].position, (Position{1e9, -3, 0.125}));
  EXPECT_EQ(g.spec.offer.categories, f.spec.offer.categories);
  EXPECT_EQ(g.spec.offer.models, f.spec.offer.models);
  EXPECT_EQ(g.spec.assign, "Zeus");
  EXPECT_TRUE(g.spec.emergency);
  EXPECT_EQ(g.spec.expires_at, 99.5);
}

TEST(BookFacts, GarbageIsRefusedWithAReason) {
  EXPECT_THAT(std::get<std::string>(decode("teleported\t1")), ::testing::HasSubstr("unknown fact"));
  EXPECT_THAT(std::get<std::string>(decode("offered\tsoon")), ::testing::HasSubstr("bad time"));
  EXPECT_THAT(std::get<std::string>(decode("offered\t1\tM1")), ::testing::HasSubstr("missing"));
  EXPECT_THAT(std::get<std::string>(decode("submitted\t0\tM\t0\t\t\t\t0\tM\tt\t999999999")),
              ::testing::HasSubstr("bad goal count"));
}

// -- offers that scale: the k best candidates, widening, one timer per instant --

TEST_F(BookTest, KBestCallsAskTheDirectoryPerMissionAndWidenWhenNobodyBids) {
  settings.offer_to = 3;
  MissionBook scaled{"Owner", settings, allocator};
  MissionSpec s = spec("M1");
  s.offer.categories = {Category::ugv};
  ASSERT_TRUE(std::holds_alternative<Actions>(scaled.submit(s, 0.0)));
  auto find = only<FindCandidates>(scaled.on_timer(announce_at(0.0), 0.0));
  ASSERT_EQ(find.requests.size(), 1u);
  EXPECT_EQ(find.requests[0].mission, "M1");
  EXPECT_EQ(find.requests[0].k, 3u);
  EXPECT_EQ(find.requests[0].near.x, 10.0) << "near its first goal";
  EXPECT_EQ(find.requests[0].categories, std::vector<Category>{Category::ugv});
  const auto out = scaled.on_candidates(find.round, std::vector<CallList>{{"M1", {robot("A"), robot("B")}, 9}}, 0.0);
  EXPECT_THAT(only<SendCall>(out).robots, ElementsAre("A", "B"));
  // Nobody bids: the next offer goes to twice as many, then four times.
  const auto none = scaled.on_timer(Timer{TimerKind::close_round, 5.0, {}, 0, find.round}, 5.0);
  find = only<FindCandidates>(scaled.on_timer(only<Timer>(none), 10.0));
  EXPECT_EQ(find.requests[0].k, 6u);
  scaled.on_candidates(find.round, std::vector<CallList>{{"M1", {robot("A")}, 9}}, 10.0);
  const auto again = scaled.on_timer(Timer{TimerKind::close_round, 15.0, {}, 0, find.round}, 15.0);
  find = only<FindCandidates>(scaled.on_timer(only<Timer>(again), 20.0));
  EXPECT_EQ(find.requests[0].k, 12u);
  // A bid resets nothing until the mission starts; then the next offer of another is narrow again.
  scaled.on_candidates(find.round, std::vector<CallList>{{"M1", {robot("A")}, 9}}, 20.0);
  scaled.on_proposal({"M1", 3, "A", 1.0, 1.0, 1.0}, 20.1);
  EXPECT_EQ(only<SendAward>(scaled.on_timer(Timer{TimerKind::close_round, 25.0, {}, 0, find.round}, 25.0)).robot, "A");
}

TEST_F(BookTest, BroadcastAsksForEveryRobot) {
  submit(spec("M1"));
  const auto find = only<FindCandidates>(book.on_timer(announce_at(0.0), 0.0));
  ASSERT_EQ(find.requests.size(), 1u);
  EXPECT_EQ(find.requests[0].k, 0u) << "offer_to 0: the thesis's broadcast";
}

TEST_F(BookTest, AwardWindowsEndingTogetherShareOneTimer) {
  submit(spec("M1"));
  submit(spec("M2"));
  keep(book.on_timer(announce_at(0.0), 0.0));
  keep(book.on_candidates(1, {robot("A"), robot("B")}, 0.0));
  keep(book.on_proposal({"M1", 1, "A", 1.0, 1.0, 1.0}, 0.1));
  keep(book.on_proposal({"M2", 1, "B", 1.0, 1.0, 1.0}, 0.1));
  const auto out = close();
  EXPECT_EQ(all<SendAward>(out).size(), 2u);
  EXPECT_EQ(all<Timer>(out).size(), 1u) << "one timer for both windows";
  const auto lapsed = book.on_timer(only<Timer>(out), 7.0);
  EXPECT_EQ(all<SendAward>(lapsed).size(), 0u) << "nobody else bid";
  EXPECT_EQ(phase("M1"), Phase::waiting);
  EXPECT_EQ(phase("M2"), Phase::waiting);
}

TEST_F(BookTest, ARoundMayCloseOnceEveryRobotCalledHasAnswered) {
  settings.close_when_answered = true;
  MissionBook quick{"Owner", settings, allocator};
  ASSERT_TRUE(std::holds_alternative<Actions>(quick.submit(spec("M1"), 0.0)));
  quick.on_timer(announce_at(0.0), 0.0);
  quick.on_candidates(1, {robot("A"), robot("B")}, 0.0);
  EXPECT_TRUE(all<SendAward>(quick.on_proposal({"M1", 1, "A", 2.0, 1.0, 1.0}, 0.1)).empty());
  EXPECT_TRUE(quick.on_refusal("M1", 1, "A", "again", 0.15).empty()) << "one answer per robot";
  EXPECT_EQ(only<SendAward>(quick.on_refusal("M1", 1, "B", "busy", 0.2)).robot, "A")
    << "closed before the bid window";
}

// A robot that finishes is free now: when rounds close once answered, what waits to be offered again
// is offered at once, not at its re-offer time; a mission not offered yet keeps its offer time.
TEST_F(BookTest, ACompletionOffersTheWaitingMissionsAgainAtOnceWhenRoundsCloseOnceAnswered) {
  for (const bool quick : {false, true}) {
    BookSettings s = settings;
    s.close_when_answered = quick;
    s.reoffer_interval = 20.0;
    MissionBook b{"Owner", s, allocator};
    b.submit(spec("M1"), 0.0);
    b.submit(spec("M2"), 0.0);
    b.submit(spec("Later", 50.0, 40.0), 0.0);
    b.on_timer(announce_at(0.0), 0.0);
    b.on_candidates(1, {robot("A")}, 0.0);
    b.on_proposal({"M1", 1, "A", 1.0, 1.0, 1.0}, 0.1);
    b.on_refusal("M2", 1, "A", "busy", 0.1);
    b.on_timer(Timer{TimerKind::close_round, 5.0, {}, 0, 1}, 5.0);
    b.on_confirm("M1", 1, "A", 1.0, 5.1);
    ASSERT_EQ(b.status("M2")->phase, Phase::waiting);
    const auto done = b.on_done("M1", 1, "A", 2.0, 7.0);
    bool announce_now = false;
    for (const auto& t : all<Timer>(done)) announce_now = announce_now || (t.kind == TimerKind::announce && t.at == 7.0);
    EXPECT_EQ(announce_now, quick) << (quick ? "offered again at once" : "at its re-offer time, as the thesis did");
    b.on_timer(announce_at(7.0), 7.0);
    EXPECT_EQ(b.status("M2")->phase, quick ? Phase::announced : Phase::waiting);
    EXPECT_EQ(b.status("Later")->phase, Phase::waiting) << "not offered before its time";
  }
}

// -- scarcity: what some robot can never do --

namespace {
struct SpyAllocator final : Allocator {
  mutable std::vector<AuctionRound> rounds;
  std::string_view name() const override { return "spy"; }
  Ranking rank(const AuctionRound& round) const override {
    rounds.push_back(round);
    return make_allocator("contract_net")->rank(round);
  }
};
} // namespace

TEST(BookScarcity, AKindOfMissionThatARobotCannotDoIsScarceInTheRound) {
  auto spy = std::make_shared<SpyAllocator>();
  MissionBook book{"Owner", BookSettings{}, spy};
  MissionSpec big = spec("Big1");
  big.offer.task = "deliverBigSample";
  book.submit(big, 0.0);
  book.submit(spec("Any1"), 0.0);
  book.on_timer(announce_at(0.0), 0.0);
  book.on_candidates(1, {robot("P3dx"), robot("Rosbot")}, 0.0);
  book.on_refusal("Big1", 1, "Rosbot", "model 'rosbot2' cannot do task 'deliverBigSample'", 0.1, true);
  book.on_refusal("Any1", 1, "P3dx", "busy", 0.1);  // a passing refusal makes nothing scarce
  book.on_proposal({"Big1", 1, "P3dx", 3.0, 1.0, 1.0}, 0.1);
  book.on_proposal({"Any1", 1, "Rosbot", 1.0, 1.0, 1.0}, 0.1);
  book.on_timer(Timer{TimerKind::close_round, 5.0, {}, 0, 1}, 5.0);
  ASSERT_EQ(spy->rounds.size(), 1u);
  EXPECT_EQ(spy->rounds.front().scarce, (std::set<std::string>{"Big1"}));
}

TEST(BookScarcity, CallsForAScarceKindOfMissionSaySo) {
  MissionBook book{"Owner", BookSettings{}, make_allocator("joint")};
  MissionSpec big = spec("Big1");
  big.offer.task = "deliverBigSample";
  book.submit(big, 0.0);
  book.on_timer(announce_at(0.0), 0.0);
  for (const auto& call : all<SendCall>(book.on_candidates(1, {robot("P3dx"), robot("Rosbot")}, 0.0)))
    EXPECT_FALSE(call.scarce) << "nobody has refused anything yet";
  book.on_refusal("Big1", 1, "Rosbot", "model 'rosbot2' cannot do task 'deliverBigSample'", 0.1, true);
  MissionSpec big2 = spec("Big2");
  big2.offer.task = "deliverBigSample";
  book.submit(big2, 1.0);
  book.submit(spec("Any2"), 1.0);
  book.on_timer(announce_at(1.0), 1.0);
  const auto calls = all<SendCall>(book.on_candidates(2, {robot("P3dx"), robot("Rosbot")}, 1.0));
  ASSERT_EQ(calls.size(), 2u);
  for (const auto& call : calls) EXPECT_EQ(call.scarce, call.mission == "Big2") << call.mission;
}
