// A drone in every state, in the thesis's warehouse on Bullet: every starting battery, and each single fault
// (crash, kill, stall, drain; in the air and on the ground) ends with every mission completed or failed with a
// documented reason, the drone on the ground, and the invariants holding; and the broken variants of the
// drones' invariants are caught.

#include "actors/actor_base.hpp"
#include "config/fault_schedule.hpp"
#include "history/invariants.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "test/runtime/run_helpers.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using ::testing::HasSubstr;

namespace {

using test::source;
using test::verdict;

runtime::PreparedRun warehouse(const config::ParameterSettings& sets = {}) {
  return runtime::prepare_run(source + "/scenarios/warehouse.yaml", sets);
}

const runtime::PreparedRun& full_warehouse() { return test::shipped("warehouse"); }

runtime::RunResult run(const runtime::PreparedRun& prepared, std::vector<std::string> faults,
                       actors::Sabotage sabotage = {}) {
  auto o = test::test_options(faults);
  o.sabotage = sabotage;
  return runtime::run_scenario(prepared, o);
}

// Every mission ended (completed, or failed with a documented reason), the drone landed, nothing broken.
void ended_well(const runtime::RunResult& r) {
  const auto& s = r.summary;
  EXPECT_EQ(s.end_reason, "all_missions_done");
  EXPECT_EQ(s.missions_completed + s.missions_failed, s.missions_declared);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_TRUE(s.verdict.ok()) << verdict(r);
  bool seen = false;
  for (const auto& e : r.history)
    if (e.kind == history::Kind::robot_final && e.robot == "Hermes") {
      seen = true;
      EXPECT_FALSE(e.ok) << "Hermes ends the run in the air";
    }
  EXPECT_TRUE(seen);
}

class EveryBattery : public ::testing::TestWithParam<int> {};

TEST_P(EveryBattery, TheWarehouseCompletesEveryMission) {
  const auto r = run(warehouse({{"battery", std::to_string(GetParam())}}), {});
  ended_well(r);
  EXPECT_EQ(r.summary.missions_completed, r.summary.missions_declared);
}

INSTANTIATE_TEST_SUITE_P(Drones, EveryBattery, ::testing::Range(35, 101, 5));

class OneFault : public ::testing::TestWithParam<const char*> {};

TEST_P(OneFault, EndsWithEveryMissionEndedAndTheDroneDown) { ended_well(run(full_warehouse(), {GetParam()})); }

// Hermes: on the ground until 5 s, inspecting in the air 6-62 s, landed 65-75 s, in the air again 76-135 s.
INSTANTIATE_TEST_SUITE_P(Drones, OneFault,
                         ::testing::Values("crash Hermes/executor at 3", "crash Hermes/executor at 20",
                                           "crash Hermes/executor at 70", "kill Hermes/executor at 50",
                                           "crash Hermes at 40", "kill Hermes at 0.5", "kill Hermes at 10.7",
                                           "kill Hermes at 70", "kill Hermes at 100", "stall Hermes at 2 for 30",
                                           "stall Hermes at 20 for 200", "stall Hermes at 100 for 60",
                                           "stall Hermes at 68 for 30", "drain Hermes at 3 by 50",
                                           "drain Hermes at 15 by 90", "drain Hermes at 30 by 40",
                                           "drain Hermes at 50 by 70", "drain Hermes at 70 by 60",
                                           "drain Hermes at 120 by 80", "crash Hermes/battery at 30",
                                           "mute Hermes at 20 for 30"));

TEST(Drones, ADroneStrandedWhereNoStationIsInReachSaysSoAndItsMissionsFailWithTheReason) {
  const auto r = run(full_warehouse(), {"drain Hermes at 50 by 70"});
  ended_well(r);
  EXPECT_EQ(r.summary.missions_failed_by_reason.at("unallocated"), 2u);
  ASSERT_TRUE(r.summary.waiting_reasons.count("M01"));
  EXPECT_EQ(r.summary.waiting_reasons.at("M01").front().kind, planning::RefusalKind::battery);
  bool out_of_reach = false;
  for (const auto& e : r.history) out_of_reach = out_of_reach || (e.kind == history::Kind::out_of_reach && e.robot == "Hermes");
  EXPECT_TRUE(out_of_reach);
}

// A charging auction whose only offer went unanswered (a lost message) ends without a spot: the drone must be
// free to ask again when it declines the next call for its battery (it stayed "charging requested" until the
// absolute deadline failed its mission; a 30-schedule chaos campaign, seed 5, run 17).
TEST(Drones, AChargingAuctionThatEndsWithoutASpotLeavesTheDroneFreeToAskAgain) {
  auto o = test::test_options({"drain Hermes at 18.8 by 26.6"});
  o.seed = 479625461;
  o.expires_after = 710.287;
  o.faults.link = {0.029, 0.32, 0.006, 0.029};
  const auto r = runtime::run_scenario(full_warehouse(), o);
  EXPECT_TRUE(r.summary.verdict.ok()) << verdict(r);
  EXPECT_EQ(r.summary.missions_completed, r.summary.missions_declared);
}

// -- broken variants --

TEST(DronesBrokenVariants, ADroneThatHoversInsteadOfLandingIsCaught) {
  // A second Clover does what the first gave up in the air; the run ends while the first hovers.
  auto prepared = warehouse();
  auto second = prepared.scenario.robots.front();
  second.name = "Hermes2";
  second.start.value.x -= 1.0;
  second.base = second.start;
  prepared.scenario.robots.push_back(second);
  actors::Sabotage s;
  s.uav_stays_airborne = true;
  const auto broken = run(prepared, {"crash Hermes/executor at 20"}, s);
  EXPECT_EQ(broken.summary.end_reason, "all_missions_done");
  EXPECT_THAT(verdict(broken), HasSubstr("grounded_at_end: Hermes is airborne when the run stops"));
  const auto fixed = run(prepared, {"crash Hermes/executor at 20"});
  EXPECT_TRUE(fixed.summary.verdict.ok()) << verdict(fixed);
}

TEST(DronesBrokenVariants, ADroneThatFliesToASpotOutOfItsReachIsCaught) {
  actors::Sabotage s;
  s.uav_ignores_reach = true;
  const auto r = run(full_warehouse(), {"drain Hermes at 50 by 70"}, s);
  EXPECT_THAT(verdict(r), HasSubstr("charged_in_reach: Hermes's battery reached 0 % while a charging spot was in reach"));
}

} // namespace
