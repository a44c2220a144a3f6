// Whole runs under faults, on the empty world and in the hospital: each kind
// of fault, what recovers it, and the invariant checker's verdict; and broken
// variants of the actors, which the checker must catch.

#include "actors/actor_base.hpp"
#include "config/fault_schedule.hpp"
#include "history/invariants.hpp"
#include "planning/book_fact.hpp"
#include "planning/mission_book.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "storage/journal.hpp"
#include "test/runtime/run_helpers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

using test::fault;
using test::source;
using test::verdict;

const runtime::PreparedRun& empty() { return test::shipped("empty"); }
const runtime::PreparedRun& hospital() { return test::shipped("hospital"); }

runtime::RunResult run(const runtime::PreparedRun& prepared, std::vector<std::string> faults,
                       config::LinkFaultSpec link = {}, actors::Sabotage sabotage = {}, fs::path out = {}) {
  auto o = test::test_options(faults);
  o.faults.link = link;
  o.sabotage = sabotage;
  o.out_dir = out;
  return runtime::run_scenario(prepared, o);
}

const history::MissionRow& row(const runtime::RunResult& r, const std::string& id) {
  for (const auto& m : r.missions)
    if (m.id == id) return m;
  static const history::MissionRow none;
  ADD_FAILURE() << "no mission " << id;
  return none;
}

std::size_t count(const runtime::RunResult& r, history::Kind kind, const std::string& name = {}) {
  std::size_t n = 0;
  for (const auto& e : r.history) n += e.kind == kind && (name.empty() || e.name == name || e.robot == name);
  return n;
}

void all_complete(const runtime::RunResult& r) {
  const auto& s = r.summary;
  EXPECT_EQ(s.end_reason, "all_missions_done");
  EXPECT_EQ(s.missions_completed, s.missions_declared);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_TRUE(s.verdict.ok()) << verdict(r);
}

} // namespace

// -- on the empty world (M03 runs on Robo0 from 5 s to 11.7 s, M04 on Robo1 from 5 s to 13.3 s) --

TEST(Faults, ACrashedRobotsMissionIsReauctionedAndTheRestartedRobotWorksAgain) {
  const auto r = run(empty(), {"crash Robo1 at 8"});
  all_complete(r);
  const auto& m = row(r, "M04");
  ASSERT_EQ(m.reasons.size(), 1u);
  EXPECT_EQ(m.reasons[0], "executor_lost");
  EXPECT_EQ(count(r, history::Kind::actor_restarted, "Robo1"), 1u);
  EXPECT_GE(r.summary.robots.at("Robo1").missions_completed, 1u) << "the restarted agent was offered work and did it";
}

TEST(Faults, AKilledRobotIsRestartedToo) {
  const auto r = run(empty(), {"kill Robo0 at 8"});
  all_complete(r);
  EXPECT_EQ(row(r, "M03").reasons, std::vector<std::string>{"executor_lost"});
  EXPECT_EQ(count(r, history::Kind::actor_restarted, "Robo0"), 1u);
}

TEST(Faults, AKilledOwnersMissionsAllCompleteAfterItsRestart) {
  for (const char* f : {"kill-owner CStation1 at 8", "crash-owner CStation1 at 2", "kill-owner CStation1 at 30"}) {
    SCOPED_TRACE(f);
    const auto r = run(empty(), {f});
    all_complete(r);
    EXPECT_EQ(count(r, history::Kind::actor_restarted, "CStation1/owner"), 1u);
    EXPECT_EQ(r.summary.missions_completed, 4u) << "today they would count as lost";
  }
}

TEST(Faults, AnOwnerKilledWhileItsExecutorsRunAsksThemAndTheirReportsStillCount) {
  // At 8 s both robots run a mission; the restarted owner finds them through the directory.
  const auto r = run(empty(), {"kill-owner CStation1 at 8"});
  all_complete(r);
  EXPECT_TRUE(row(r, "M03").reasons.empty()) << "M03 was not offered again: it kept running on Robo0";
  EXPECT_TRUE(row(r, "M04").reasons.empty());
}

TEST(Faults, AnOwnerRestartedWhileTheDirectoryRestartsDoesNotTakeItsExecutorsForDown) {
  // The restarted directory lists no robot until their next status reports: the owner asks again
  // at its next refreshes instead of re-offering missions that still run (found by a chaos campaign,
  // where the re-offered mission then ran on two robots at once).
  for (const char* directory : {"kill directory at 8.5", "kill directory at 9"}) {
    SCOPED_TRACE(directory);
    const auto r = run(empty(), {"kill-owner CStation1 at 8", directory});
    all_complete(r);
    EXPECT_TRUE(row(r, "M03").reasons.empty()) << "M03 kept running on Robo0";
    EXPECT_TRUE(row(r, "M04").reasons.empty()) << "M04 kept running on Robo1";
  }
}

TEST(Faults, ModuleCrashesAndKillsAreRecoveredByTheAgent) {
  for (const char* f : {"crash Robo0/executor at 8", "kill Robo1/battery at 8", "crash Robo0/bidder at 3",
                        "kill Robo1/reporter at 3"}) {
    SCOPED_TRACE(f);
    const auto r = run(empty(), {f});
    all_complete(r);
    EXPECT_EQ(count(r, history::Kind::actor_restarted), 1u);
  }
}

TEST(Faults, AStuckRobotFinishesLateOrHandsItsMissionOver) {
  const auto late = run(empty(), {"stall Robo1 at 6 for 10"});
  all_complete(late);
  EXPECT_GT(row(late, "M04").actual, 8.3 + 9.0) << "10 s stuck on the way";
  const auto over = run(empty(), {"stall Robo1 at 6 for 80"});
  all_complete(over);
  EXPECT_EQ(row(over, "M04").reasons, std::vector<std::string>{"timeout"}) << "past its 50 s deadline";
}

TEST(Faults, ARobotThatNeverAnswersHasItsMissionWithdrawnAndDoneByAnother) {
  const auto r = run(empty(), {"mute Robo1 at 1"});
  all_complete(r);
  EXPECT_EQ(r.summary.robots.at("Robo1").missions_completed, 0u);
  EXPECT_EQ(r.summary.robots.at("Robo0").missions_completed, 4u);
}

TEST(Faults, ASuddenBatteryLossSendsTheRobotChargingAndTheSpotIsReleased) {
  const auto r = run(empty(), {"drain Robo0 at 7 by 75"});
  all_complete(r);
  EXPECT_EQ(row(r, "M03").reasons, std::vector<std::string>{"low_battery"});
  EXPECT_EQ(count(r, history::Kind::spot_reserved), count(r, history::Kind::spot_released));
  EXPECT_GE(r.summary.charging_completed, 1u);
}

TEST(Faults, ServicesThatCrashAreRestartedBehindTheirFronts) {
  for (const char* f : {"kill directory at 3", "crash directory at 20", "kill logger at 4", "crash logger at 9",
                        "kill CStation1 at 3", "crash CStation2/Spot1 at 3"}) {
    SCOPED_TRACE(f);
    const auto r = run(empty(), {f});
    all_complete(r);
    EXPECT_GE(count(r, history::Kind::actor_restarted), 1u);
  }
}

TEST(Faults, LostDelayedDuplicatedAndReorderedMessagesChangeNoOutcome) {
  const auto r = run(empty(), {}, {0.05, 0.5, 0.05, 0.05});
  all_complete(r);
  const auto& links = r.summary.link_faults;
  EXPECT_GT(links.at("dropped"), 0u);
  EXPECT_GT(links.at("duplicated"), 0u);
  EXPECT_GT(links.at("delayed"), 0u);
  EXPECT_GT(links.at("reordered"), 0u);
}

TEST(Faults, EveryActorOfARunIsFreedWhenItEnds) {
  // Actors hold handles to each other (a station and its spots, an agent and its modules, the
  // directory and the robots it lists): they let go of them when they terminate, or a campaign of
  // runs keeps every run's actors alive (10,000 chaos runs grew to 2.4 GB).
  const std::size_t before = actors::live_actors();
  run(empty(), {});
  run(empty(), {"crash Robo1 at 8", "kill CStation1 at 3", "kill-owner CStation1 at 9", "kill directory at 4"},
      {0.02, 0.2, 0.02, 0.02});
  EXPECT_EQ(actors::live_actors(), before);
}

TEST(Faults, ASchedulerOfFaultsIsDeterministicUnderTheSeed) {
  const auto a = run(empty(), {"crash Robo0 at 8", "kill-owner CStation1 at 12"}, {0.02, 0.2, 0.01, 0.01});
  const auto b = run(empty(), {"crash Robo0 at 8", "kill-owner CStation1 at 12"}, {0.02, 0.2, 0.01, 0.01});
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) ASSERT_EQ(a.history[i], b.history[i]) << "event " << i;
}

// -- in the hospital, on Bullet --

TEST(FaultsInTheHospital, TheIssuesExamplesAllEndWithEveryMissionDone) {
  const auto r = run(hospital(), {"crash Thor at 120", "kill-owner CStation1 at 30", "stall Afrodite at 200 for 60"});
  all_complete(r);
  EXPECT_EQ(count(r, history::Kind::fault_injected), 3u);
  EXPECT_EQ(count(r, history::Kind::actor_restarted), 2u);
}

TEST(FaultsInTheHospital, AStationKilledWhileARobotChargesEndsTheSessionAtOnce) {
  // Thor docks at CStation1/Spot3 at 215 s and would be full at 237 s.
  const auto r = run(hospital(), {"kill CStation1 at 225"});
  all_complete(r);
  double ended = -1;
  for (const auto& e : r.history)
    if (e.kind == history::Kind::charge_ended && e.robot == "Thor" && ended < 0) ended = e.time;
  EXPECT_NEAR(ended, 225.0, 0.5) << "the spot went down with its station: Thor stops waiting for it";
}

TEST(FaultsInTheHospital, AKilledOwnersJournalOnDiskRebuildsItsBookInAFreshProcess) {
  const fs::path out = fs::temp_directory_path() / ("hemuro_faults_" + std::to_string(::getpid())) / "journal-test";
  fs::remove_all(out);
  const auto r = run(hospital(), {"kill-owner CStation1 at 150"}, {}, {}, out);
  all_complete(r);
  // What another process (a standby) would do: open the file, replay it.
  auto journal = storage::file_journals(out / "journal")->open("CStation1/owner");
  std::vector<planning::BookFact> facts;
  for (const auto& line : journal->read()) facts.push_back(std::get<planning::BookFact>(planning::decode(line)));
  planning::MissionBook book{"CStation1", {}, planning::make_allocator("joint")};
  book.restore(facts, 1000.0);
  EXPECT_EQ(book.missions().size(), 8u);
  EXPECT_EQ(book.open_count(), 0u) << "every mission ended, as journaled";
  fs::remove_all(out);
}

// -- broken variants: the checker must be able to fail --

TEST(BrokenVariants, AnOwnerThatForgetsItsMissionsIsCaught) {
  actors::Sabotage s;
  s.owner_forgets_missions = true;
  const auto r = run(empty(), {"kill-owner CStation1 at 8"}, {}, s);
  ASSERT_FALSE(r.summary.verdict.ok());
  EXPECT_THAT(verdict(r), HasSubstr("mission_ends_once: M01 never ended, and no owner held it"));
}

TEST(BrokenVariants, ARobotThatCompletesAMissionTwiceIsCaught) {
  actors::Sabotage s;
  s.robot_completes_twice = true;
  const auto r = run(empty(), {}, {}, s);
  ASSERT_FALSE(r.summary.verdict.ok());
  EXPECT_THAT(verdict(r), HasSubstr("single_executor: M0"));
  EXPECT_THAT(verdict(r), HasSubstr("was executed twice"));
}

TEST(BrokenVariants, AStationThatNeverFreesASpotIsCaught) {
  actors::Sabotage s;
  s.spot_never_frees = true;
  const auto r = run(hospital(), {}, {}, s);
  ASSERT_FALSE(r.summary.verdict.ok());
  EXPECT_THAT(verdict(r), HasSubstr("spots_released: CStation"));
  EXPECT_THAT(verdict(r), HasSubstr("which is no longer charging there"));
}
