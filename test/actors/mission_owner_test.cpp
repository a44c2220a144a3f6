// Contract-Net from the owner's side, against scripted robots, on the virtual
// clock: winner selection, fallbacks, re-offers and every timeout.

#include "actors/mission_owner.hpp"

#include "fakes.hpp"
#include "virtual_run.hpp"

#include <gtest/gtest.h>

using namespace hemuro;
using namespace hemuro::test_support;
using Script = FakeRobotScript;

namespace {

planning::MissionSpec mission(std::string id, double deadline = 50.0, double at = 0.0) {
  planning::MissionSpec m;
  m.offer.mission = std::move(id);
  m.offer.task = "inspectPlace";
  m.offer.goals = {{"B", {10, 0, 0}}};
  m.offer.deadline = deadline;
  m.offer_at = at;
  return m;
}

struct OwnerTest : ::testing::Test {
  VirtualRun run;
  Journal journal = std::make_shared<std::vector<Received>>();

  proto::RobotPublic robot(Script s) {
    return run.keep(spawn_fake_robot(run.sys(), std::move(s), run.env.services.directory, run.origin(), journal));
  }

  void owner(std::vector<planning::MissionSpec> missions, std::string allocator = "contract_net", int max_realloc = 20) {
    actors::OwnerConfig cfg;
    cfg.name = "Owner";
    cfg.missions = std::move(missions);
    cfg.auction.max_reallocations = max_realloc;
    cfg.allocator = planning::make_allocator(allocator);
    run.keep(actors::spawn_mission_owner(run.sys(), run.env, cfg));
  }

  history::MissionRow row(const std::string& id) { return run.row(id); }
};

} // namespace

TEST_F(OwnerTest, LowestPriceWinsAfterTheBidWindowAndTheOthersAreRejected) {
  robot({.name = "A", .price = 2.0});
  robot({.name = "B", .price = 1.0});
  owner({mission("M1")});
  run.run_until(4.9);
  EXPECT_EQ(count(journal, "cfp M1 #1"), 2);
  EXPECT_EQ(count(journal, "accept M1 #1"), 0) << "nothing is awarded before the 5 s bid window closes";
  run.run_until(20);
  EXPECT_DOUBLE_EQ(first_time(journal, "accept M1 #1"), 5.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "start M1 #1"), 5.0);
  EXPECT_EQ(count(journal, "reject M1 #1"), 1);
  EXPECT_EQ(row("M1").status, "Complete");
  EXPECT_EQ(row("M1").executor, "B");
  EXPECT_DOUBLE_EQ(row("M1").finished, 6.0) << "B reports done 1 s after its start";
}

TEST_F(OwnerTest, TiesGoToTheEarliestBid) {
  robot({.name = "Late", .price = 1.0, .latency = 0.2});
  robot({.name = "Early", .price = 1.0, .latency = 0.1});
  owner({mission("M1")});
  run.run_until(20);
  EXPECT_EQ(row("M1").executor, "Early");
}

TEST_F(OwnerTest, SilentWinnerLosesTheAwardAfterTheAwardWindow) {
  robot({.name = "A", .price = 1.0, .on_accept = Script::OnAccept::ignore});
  robot({.name = "B", .price = 2.0});
  owner({mission("M1")});
  run.run_until(20);
  EXPECT_DOUBLE_EQ(first_time(journal, "accept M1 #1"), 5.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "start M1 #1"), 7.0) << "next best after the 2 s award window";
  EXPECT_EQ(row("M1").executor, "B");
}

TEST_F(OwnerTest, RefusingWinnerFallsBackAtOnce) {
  robot({.name = "A", .price = 1.0, .on_accept = Script::OnAccept::refuse});
  robot({.name = "B", .price = 2.0});
  owner({mission("M1")});
  run.run_until(20);
  EXPECT_DOUBLE_EQ(first_time(journal, "start M1 #1"), 5.0);
  EXPECT_EQ(row("M1").executor, "B");
}

TEST_F(OwnerTest, NoBidderLeftMeansOfferedAgainAfterTheReofferInterval) {
  robot({.name = "A", .price = 1.0, .on_accept = Script::OnAccept::ignore});
  robot({.name = "B", .price = 2.0, .on_accept = Script::OnAccept::ignore});
  owner({mission("M1")});
  run.run_until(30);
  // 5 s bids, 2 s for A, 2 s for B, then 5 s before the next offer.
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M1 #2"), 14.0);
  EXPECT_EQ(row("M1").status, "Allocating");
}

TEST_F(OwnerTest, NoBidsAtAllMeansOfferedAgainEveryInterval) {
  robot({.name = "A", .bids = false});
  owner({mission("M1")});
  run.run_until(21);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M1 #2"), 10.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M1 #3"), 20.0);
  EXPECT_EQ(row("M1").auctions, 3u);
}

TEST_F(OwnerTest, SilentExecutorIsWithdrawnByTheWatchdogAndReauctioned) {
  robot({.name = "A", .price = 1.0, .on_start = Script::OnStart::ignore});
  owner({mission("M1", 50.0)});
  run.run_until(70);
  // Started at 5; deadline 50 s plus 10 s of grace.
  EXPECT_DOUBLE_EQ(first_time(journal, "cancel M1 #1"), 65.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M1 #2"), 65.0);
  ASSERT_EQ(row("M1").reasons.size(), 1u);
  EXPECT_EQ(row("M1").reasons[0], "owner_timeout");
}

TEST_F(OwnerTest, ReportedFailureIsReauctionedUntilTheLimitThenFailed) {
  robot({.name = "A", .price = 1.0, .on_start = Script::OnStart::fail});
  owner({mission("M1")}, "contract_net", 2);
  run.run_until(100);
  const auto& r = row("M1");
  EXPECT_EQ(r.status, "Failed");
  EXPECT_EQ(r.reallocations, 3);
  EXPECT_EQ(r.reasons, (std::vector<std::string>{"low_battery", "low_battery", "low_battery", "gave_up:retry_limit"}));
  EXPECT_EQ(history::count(run.history()).reallocations_by_reason.at("low_battery"), 3u);
  EXPECT_EQ(history::count(run.history()).failed, 1u);
}

TEST_F(OwnerTest, ExecutorThatGoesDownIsReplaced) {
  auto a = robot({.name = "A", .price = 1.0, .on_start = Script::OnStart::ignore});
  robot({.name = "B", .price = 2.0});
  owner({mission("M1")});
  run.run_until(6);
  ASSERT_DOUBLE_EQ(first_time(journal, "start M1 #1"), 5.0);
  caf::anon_send_exit(a, caf::exit_reason::kill);
  run.run_until(30);
  ASSERT_EQ(row("M1").reasons.size(), 1u);
  EXPECT_EQ(row("M1").reasons[0], "executor_lost");
  EXPECT_EQ(row("M1").status, "Complete");
  EXPECT_EQ(row("M1").executor, "B");
}

TEST_F(OwnerTest, MissionsOfferedTogetherShareOneRound) {
  robot({.name = "A", .price = 1.0});
  owner({mission("M1"), mission("M2"), mission("M3", 50.0, 3.0)});
  run.run_until(4);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M1 #1"), 0.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M2 #1"), 0.0);
  EXPECT_DOUBLE_EQ(first_time(journal, "cfp M3 #1"), 3.0) << "offered at its own time";
  run.run_until(60);
  EXPECT_EQ(history::count(run.history()).completed, 3u) << "one robot does all three, one after the other";
}

// An owner lost with its node after journaling a submission or an end, and before its trace left: the
// owner that takes over from the journal traces them again, and the recorder keeps each once.
TEST_F(OwnerTest, ARestartedOwnerTracesItsJournaledSubmissionsAndEndsAgainAndTheRecorderKeepsEachOnce) {
  using planning::BookFact;
  const auto m1 = mission("M1");
  auto journal_of_owner = run.env.run->journals->open(actors::owner_actor_name("Owner"));
  for (BookFact f : {BookFact{.kind = BookFact::Kind::submitted, .mission = "M1", .spec = m1},
                     BookFact{.kind = BookFact::Kind::offered, .time = 1, .mission = "M1", .auction = 1},
                     BookFact{.kind = BookFact::Kind::started, .time = 6, .mission = "M1", .auction = 1, .robot = "A",
                              .value = 5.0, .begin_by = 6.0},
                     BookFact{.kind = BookFact::Kind::completed, .time = 12, .mission = "M1", .auction = 1,
                              .robot = "A", .value = 6.0}})
    journal_of_owner->append(planning::encode(f), false);
  owner({m1});
  run.run_until(1);
  EXPECT_EQ(run.count(history::Kind::mission_submitted), 1u) << "the journaled submission was not traced again";
  EXPECT_EQ(run.count(history::Kind::mission_completed), 1u) << "the journaled completion was not traced again";
  EXPECT_EQ(run.count(history::Kind::mission_offered), 0u) << "a completed mission was offered again";
  EXPECT_EQ(run.progress->booked.load(), 1u);
  EXPECT_EQ(run.progress->ended.load(), 1u);
  EXPECT_EQ(row("M1").status, "Complete");

  // Traced again once more (another takeover): the recorder already holds both.
  history::Event submitted{.kind = history::Kind::mission_submitted, .mission = "M1"};
  history::Event completed{.kind = history::Kind::mission_completed, .mission = "M1", .auction = 1};
  for (const auto& e : {submitted, completed}) caf::anon_send(run.env.services.recorder, proto::Trace{e, true});
  run.run_until(2);
  EXPECT_EQ(run.count(history::Kind::mission_submitted), 1u);
  EXPECT_EQ(run.count(history::Kind::mission_completed), 1u);
  // A first trace is always kept: a second end traced as new is the checker's to catch.
  caf::anon_send(run.env.services.recorder, proto::Trace{completed});
  run.run_until(3);
  EXPECT_EQ(run.count(history::Kind::mission_completed), 2u);
  EXPECT_EQ(run.progress->ended.load(), 1u);
}
