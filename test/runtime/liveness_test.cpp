// Nothing stalls and nothing fails in silence: repeated and lost messages cost at most a protocol timeout,
// never a watchdog period; a mission no robot can do ends at once with every robot's reason; one that only
// waits without progress ends after the wait bound with the reasons; and the broken variants of the
// liveness checks are caught.

#include "actors/actor_base.hpp"
#include "history/invariants.hpp"
#include "history/refusals.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "test/runtime/run_files.hpp"
#include "test/runtime/run_helpers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

using test::source;
using test::verdict;

const runtime::PreparedRun& empty() { return test::shipped("empty"); }
const runtime::PreparedRun& hospital() { return test::shipped("hospital"); }

runtime::RunResult run(const runtime::PreparedRun& prepared, config::LinkFaultSpec link = {}, actors::Sabotage sabotage = {},
                       std::uint64_t seed = 1, fs::path out = {}) {
  auto o = test::test_options();
  o.faults.link = link;
  o.sabotage = sabotage;
  o.seed = seed;
  o.out_dir = out;
  return runtime::run_scenario(prepared, o);
}

std::size_t owner_timeouts(const runtime::RunResult& r) {
  auto it = r.summary.reallocations_by_reason.find("owner_timeout");
  return it == r.summary.reallocations_by_reason.end() ? 0 : it->second;
}

// Repeated messages change nothing: the run is the clean run, event for event.
void same_as_clean(const runtime::PreparedRun& prepared) {
  const auto clean = run(prepared);
  const auto repeated = run(prepared, {0.0, 0.0, 0.2, 0.0});
  EXPECT_TRUE(repeated.summary.verdict.ok()) << verdict(repeated);
  EXPECT_GT(repeated.summary.link_faults.at("duplicated"), 0u);
  EXPECT_EQ(repeated.summary.missions_completed, clean.summary.missions_completed);
  EXPECT_EQ(repeated.summary.makespan_s, clean.summary.makespan_s);
  EXPECT_EQ(repeated.missions.size(), clean.missions.size());
  for (std::size_t i = 0; i < clean.missions.size() && i < repeated.missions.size(); ++i) {
    EXPECT_EQ(repeated.missions[i].executor, clean.missions[i].executor) << clean.missions[i].id;
    EXPECT_EQ(repeated.missions[i].finished, clean.missions[i].finished) << clean.missions[i].id;
  }
}

// Lost messages cost at most a protocol timeout each: the same missions complete, no watchdog ever fires (the
// owner hears of every give-up: outcomes_heard holds), though the allocation may differ (a lost bid or award).
void no_stall(const runtime::PreparedRun& prepared) {
  const auto clean = run(prepared);
  const auto lossy = run(prepared, {0.05, 0.0, 0.0, 0.0});
  EXPECT_TRUE(lossy.summary.verdict.ok()) << verdict(lossy);
  EXPECT_GT(lossy.summary.link_faults.at("dropped"), 0u);
  EXPECT_EQ(lossy.summary.missions_completed, clean.summary.missions_completed);
  EXPECT_EQ(owner_timeouts(lossy), 0u) << "a watchdog stall";
}

TEST(Liveness, RepeatedMessagesOnTheEmptyWorldChangeNothing) { same_as_clean(empty()); }
TEST(Liveness, LostMessagesOnTheEmptyWorldStallNothing) { no_stall(empty()); }
TEST(Liveness, RepeatedMessagesInTheHospitalChangeNothing) { same_as_clean(hospital()); }
TEST(Liveness, LostMessagesInTheHospitalStallNothing) { no_stall(hospital()); }

// -- missions nobody takes --

// The empty world's fleet is generic UGVs: a flight no robot of it can do, added to its missions.
runtime::PreparedRun with_mission(const runtime::PreparedRun& base, std::string task, std::vector<std::string> models = {},
                                  double unallocated_wait = -1) {
  runtime::PreparedRun r = base;
  config::MissionSpec m = r.scenario.missions.front();
  m.id = "M99";
  m.task = std::move(task);
  m.models = std::move(models);
  r.scenario.missions.push_back(m);
  if (unallocated_wait >= 0) r.scenario.auction.unallocated_wait = unallocated_wait;
  return r;
}

using test::read;

TEST(Unallocated, AMissionNoRobotCanDoEndsAtOnceWithEveryRobotsReason) {
  const fs::path out = fs::temp_directory_path() / ("hemuro_unallocated_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = run(with_mission(empty(), "checkPosition"), {}, {}, 1, out);
  EXPECT_TRUE(r.summary.verdict.ok()) << verdict(r);
  EXPECT_EQ(r.summary.end_reason, "all_missions_done");
  EXPECT_EQ(r.summary.missions_failed_by_reason.at("no_capable_robot"), 1u);
  double failed_at = -1;
  for (const auto& e : r.history)
    if (e.kind == history::Kind::mission_failed && e.mission == "M99") failed_at = e.time;
  EXPECT_GE(failed_at, 0.0);
  EXPECT_LT(failed_at, 10.0) << "within the first round";
  // Every robot and its reason: in the history, the summary and the event log.
  ASSERT_TRUE(r.summary.waiting_reasons.count("M99"));
  const auto& reasons = r.summary.waiting_reasons.at("M99");
  EXPECT_EQ(reasons.size(), empty().scenario.robots.size());
  for (const auto& why : reasons) {
    EXPECT_EQ(why.kind, planning::RefusalKind::incapable);
    EXPECT_THAT(why.reason, HasSubstr("cannot do task 'checkPosition'"));
  }
  const auto log = read(out / "events.log");
  EXPECT_THAT(log, HasSubstr("Mission M99 failed: no robot can do it: Robo0: model 'generic_ugv' cannot do task 'checkPosition'"));
  EXPECT_THAT(read(out / "summary.json"), HasSubstr("\"no_capable_robot\": 1"));
  fs::remove_all(out);
}

TEST(Unallocated, AMissionFilteredToNoRobotOfTheFleetWaitsItsBoundThenFailsSayingWhy) {
  const auto r = run(with_mission(empty(), "inspectPlace", {"clover"}, 60.0));
  EXPECT_TRUE(r.summary.verdict.ok()) << verdict(r);
  EXPECT_EQ(r.summary.missions_failed_by_reason.at("unallocated"), 1u);
  ASSERT_TRUE(r.summary.waiting_reasons.count("M99"));
  EXPECT_EQ(r.summary.waiting_reasons.at("M99").front().reason, "no robot passes its filters");
  double failed_at = -1;
  for (const auto& e : r.history)
    if (e.kind == history::Kind::mission_failed && e.mission == "M99") failed_at = e.time;
  EXPECT_GE(failed_at, 60.0);
  EXPECT_LT(failed_at, 80.0);
}

// -- broken variants of the liveness check --

TEST(LivenessBrokenVariants, ARobotThatGivesItsReservationUpSilentlyIsCaught) {
  // Lost messages: some StartMission never arrives, and the robot's reservation lapses.
  actors::Sabotage s;
  s.robot_gives_up_silently = true;
  const auto r = run(empty(), {0.3, 0.0, 0.0, 0.0}, s, 3);
  EXPECT_THAT(verdict(r), HasSubstr("outcomes_heard"));
  EXPECT_THAT(verdict(r), HasSubstr("(no start), but its owner had it running until"));
  EXPECT_THAT(verdict(run(empty(), {0.3, 0.0, 0.0, 0.0}, {}, 3)), ::testing::Not(HasSubstr("outcomes_heard")));
}

TEST(LivenessBrokenVariants, AnOwnerThatCancelsAMissionWhoseConfirmCameTwiceIsCaught) {
  actors::Sabotage s;
  s.owner_cancels_repeated_confirm = true;
  const auto r = run(empty(), {0.0, 0.0, 0.3, 0.0}, s);
  EXPECT_THAT(verdict(r), HasSubstr("outcomes_heard"));
  EXPECT_THAT(verdict(r), HasSubstr("(cancelled), but its owner had it running until"));
}

} // namespace
