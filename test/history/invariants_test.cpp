// The invariant checker on small histories written by hand: each invariant
// holds on a good history and fails, by name, on the bad one next to it.

#include "history/invariants.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro::history;
using ::testing::HasSubstr;

namespace {

Event ev(double t, Kind k) {
  Event e;
  e.time = t;
  e.kind = k;
  return e;
}

Event mission(double t, Kind k, std::string id, std::string robot = {}, std::uint32_t auction = 1) {
  Event e = ev(t, k);
  e.mission = std::move(id);
  e.owner = "CS";
  e.robot = std::move(robot);
  e.auction = auction;
  if (k == Kind::mission_submitted) e.value = 50.0;  // its relative deadline
  return e;
}

Event exec(double t, Kind k, std::string robot, std::string id, std::uint32_t auction = 1, bool ok = true) {
  Event e = ev(t, k);
  e.robot = std::move(robot);
  e.mission = std::move(id);
  e.auction = auction;
  e.owner = "CS";
  e.ok = ok;
  return e;
}

Event named(double t, Kind k, std::string name, std::string reason = {}) {
  Event e = ev(t, k);
  e.name = std::move(name);
  e.reason = std::move(reason);
  return e;
}

Event spot(double t, Kind k, std::string robot, std::string request, std::string where, double expiry = 0) {
  Event e = ev(t, k);
  e.robot = std::move(robot);
  e.name = std::move(request);
  e.station = std::move(where);
  e.value = expiry;
  return e;
}

Event ended(double t, std::string reason = "all_missions_done") { return named(t, Kind::run_ended, {}, std::move(reason)); }

// M1 done by A, cleanly.
History good() {
  return {mission(0, Kind::mission_submitted, "M1"),
          mission(0, Kind::mission_offered, "M1"),
          mission(5, Kind::mission_awarded, "M1", "A"),
          mission(5, Kind::mission_started, "M1", "A"),
          exec(5, Kind::execution_began, "A", "M1"),
          exec(20, Kind::execution_ended, "A", "M1"),
          mission(20, Kind::mission_completed, "M1", "A"),
          ended(20)};
}

std::vector<std::string> broken(const History& h) {
  std::vector<std::string> out;
  for (const auto& v : check(h, Bounds{}).violations) out.push_back(v.invariant + ": " + v.detail);
  return out;
}

std::string joined(const History& h) {
  std::string s;
  for (const auto& v : broken(h)) s += v + "\n";
  return s;
}

} // namespace

TEST(Invariants, ACleanRunHoldsThemAll) {
  const auto v = check(good(), Bounds{});
  EXPECT_TRUE(v.ok()) << joined(good());
  EXPECT_EQ(v.missions, 1u);
  EXPECT_EQ(invariant_names().size(), 11u);
}

TEST(Invariants, AMissionThatEndsTwiceOrNeverIsCaught) {
  auto twice = good();
  twice.insert(twice.end() - 1, mission(21, Kind::mission_failed, "M1"));
  EXPECT_THAT(joined(twice), HasSubstr("mission_ends_once: M1 ended 2 times"));

  History lost = {mission(0, Kind::mission_submitted, "M1"), mission(0, Kind::mission_offered, "M1"), ended(30, "max_time")};
  EXPECT_THAT(joined(lost), HasSubstr("mission_ends_once: M1 never ended, and no owner held it"));
  lost.insert(lost.end() - 1, mission(30, Kind::mission_open, "M1"));
  EXPECT_THAT(joined(lost), ::testing::Not(HasSubstr("mission_ends_once"))) << "reported open by its owner";
  EXPECT_THAT(joined(lost), HasSubstr("terminated: the run ended by max_time"));
}

TEST(Invariants, TwoRobotsRunningOneMissionAtOnceAreCaught) {
  auto h = good();
  h.insert(h.begin() + 5, exec(10, Kind::execution_began, "B", "M1", 2));
  h.insert(h.begin() + 7, exec(25, Kind::execution_ended, "B", "M1", 2, false));
  EXPECT_THAT(joined(h), HasSubstr("single_executor: M1 ran on A (from 5.000) and B (from 10.000) at once"));

  auto after = good();  // B starts once A has stopped: fine
  after.insert(after.end() - 2, exec(20, Kind::execution_began, "B", "M1", 2));
  after.insert(after.end() - 2, exec(22, Kind::execution_ended, "B", "M1", 2, false));
  EXPECT_THAT(joined(after), ::testing::Not(HasSubstr("single_executor")));

  auto again = good();  // the same award run twice
  again.insert(again.end() - 1, exec(21, Kind::execution_began, "A", "M1"));
  again.insert(again.end() - 1, exec(30, Kind::execution_ended, "A", "M1"));
  EXPECT_THAT(joined(again), HasSubstr("auction 1 was executed twice"));
}

TEST(Invariants, ACompletionByARobotThatWentDownIsCaught) {
  auto h = good();
  h.insert(h.begin() + 5, named(12, Kind::actor_down, "A", "kill"));
  EXPECT_THAT(joined(h), HasSubstr("completed_by_live_robot: M1 was booked completed by A"));
}

TEST(Invariants, ASpotLeftHeldForARobotThatLeftOrWentDownIsCaught) {
  auto h = good();
  h.insert(h.end() - 1, spot(1, Kind::spot_reserved, "A", "A#1", "CS/Spot1", 100));
  h.insert(h.end() - 1, exec(1, Kind::execution_began, "A", "A#1"));
  h.back().owner.clear();
  h.insert(h.end() - 1, spot(2, Kind::spot_occupied, "A", "A#1", "CS/Spot1"));
  auto charging = h;
  charging.back().time = 30;
  EXPECT_THAT(joined(charging), ::testing::Not(HasSubstr("spots_released"))) << "still charging when the run ended";
  auto left = h;
  Event done = exec(10, Kind::execution_ended, "A", "A#1");
  done.owner.clear();
  left.insert(left.end() - 1, done);
  left.back().time = 30;
  EXPECT_THAT(joined(left), HasSubstr("spots_released: CS/Spot1 is still occupied for A (request A#1), which is no longer charging there"));
  auto down = h;
  down.insert(down.end() - 1, named(10, Kind::actor_down, "A", "kill"));
  down.back().time = 30;
  EXPECT_THAT(joined(down), HasSubstr("spots_released: CS/Spot1 is still held for A, which is down"));
  auto released = left;
  released.insert(released.end() - 1, spot(10, Kind::spot_released, "A", "A#1", "CS/Spot1"));
  EXPECT_THAT(joined(released), ::testing::Not(HasSubstr("spots_released")));
}

TEST(Invariants, ABoundedStepLeftOpenIsCaught) {
  auto h = good();
  Event opened = named(1, Kind::step_opened, "M1#1/award/0", "award");
  opened.owner = "CS";
  opened.value = 2.0;
  h.insert(h.end() - 1, opened);
  EXPECT_THAT(joined(h), HasSubstr("steps_bounded: step M1#1/award/0 (award) was never closed"));
  Event closed = named(3, Kind::step_closed, "M1#1/award/0", "confirmed");
  auto ok = h;
  ok.insert(ok.end() - 1, closed);
  EXPECT_THAT(joined(ok), ::testing::Not(HasSubstr("steps_bounded")));
  auto late = h;
  closed.time = 40;
  late.insert(late.end() - 1, closed);
  EXPECT_THAT(joined(late), HasSubstr("lasted 39.000 s, bound 2.000 s"));
  auto owner_restarted = h;
  owner_restarted.insert(owner_restarted.end() - 1, named(2, Kind::actor_down, "CS/owner", "kill"));
  EXPECT_THAT(joined(owner_restarted), ::testing::Not(HasSubstr("steps_bounded"))) << "the owner's steps ended with it";
  // Its owner's node was frozen for 36 s meanwhile (below the connection timeout: never declared lost):
  // the step is late by that much, no more.
  Event frozen = named(2, Kind::fault_injected, "CS/owner", "frozen-with-node");
  frozen.value = 36.0;
  auto paused = h;
  paused.insert(paused.end() - 1, frozen);
  paused.insert(paused.end() - 1, closed);
  EXPECT_THAT(joined(paused), ::testing::Not(HasSubstr("steps_bounded")));
  frozen.value = 20.0;
  auto too_late = h;
  too_late.insert(too_late.end() - 1, frozen);
  too_late.insert(too_late.end() - 1, closed);
  EXPECT_THAT(joined(too_late), HasSubstr("lasted 39.000 s, bound 2.000 s"));
  frozen.name = "Other/owner";
  frozen.value = 36.0;
  auto other = h;
  other.insert(other.end() - 1, frozen);
  other.insert(other.end() - 1, closed);
  EXPECT_THAT(joined(other), HasSubstr("lasted 39.000 s")) << "another owner's freeze excuses nothing";
}

TEST(Invariants, AChargingRequestThatNeverEndsIsCaughtUnlessItsBatteryManagerWentDown) {
  auto h = good();
  h.back().time = 200;  // the run went on long after the request
  Event request = spot(1, Kind::charge_requested, "A", "A#1", {});
  h.insert(h.end() - 1, request);
  EXPECT_THAT(joined(h), HasSubstr("steps_bounded: charging request A#1 of A never ended"));
  auto crashed = h;
  crashed.insert(crashed.end() - 1, named(2, Kind::actor_down, "A/battery", "crash"));
  EXPECT_THAT(joined(crashed), ::testing::Not(HasSubstr("charging request"))) << "the auction ended with its module";
  auto other = h;
  other.insert(other.end() - 1, named(2, Kind::actor_down, "A/executor", "crash"));
  EXPECT_THAT(joined(other), HasSubstr("charging request A#1 of A never ended")) << "another module holds no auction";
}

TEST(Invariants, AnExecutionPastItsDeadlineAndAStartNobodyEndsAreCaught) {
  auto h = good();
  h[5].time = 80;  // A ran from 5 to 80 against a 50 s deadline
  h[6].time = 80;
  h.back().time = 80;
  EXPECT_THAT(joined(h), HasSubstr("steps_bounded: A ran M1 for 75.000 s, past its 50.000 s deadline"));
  EXPECT_THAT(joined(h), HasSubstr("was neither reported nor withdrawn within 60.000 s"));
}

TEST(Invariants, ABatteryOutsideZeroToHundredIsCaught) {
  auto h = good();
  Event s = ev(3, Kind::robot_sample);
  s.robot = "A";
  s.battery = -0.5;
  h.insert(h.begin() + 2, s);
  EXPECT_THAT(joined(h), HasSubstr("battery_in_range: A's battery at -0.500 %"));
}

TEST(Invariants, AHistoryWithoutAnEndIsCaught) {
  auto h = good();
  h.pop_back();
  EXPECT_THAT(joined(h), HasSubstr("terminated: the history has no end of run"));
}

namespace {

Event battery_at(double t, std::string robot, double level) {
  Event e = ev(t, Kind::robot_sample);
  e.robot = std::move(robot);
  e.battery = level;
  return e;
}

Event final_state(double t, std::string robot, bool airborne) {
  Event e = ev(t, Kind::robot_final);
  e.robot = std::move(robot);
  e.ok = airborne;
  e.position = {1, 2, airborne ? 1.5 : 0.0};
  return e;
}

History with(History h, std::vector<Event> more) {
  const Event end = h.back();
  h.pop_back();
  h.insert(h.end(), more.begin(), more.end());
  h.push_back(end);
  return h;
}

} // namespace

TEST(Invariants, ABatteryEmptyWhileASpotWasInReachIsAViolation) {
  EXPECT_TRUE(broken(with(good(), {battery_at(10, "A", 20.0)})).empty());
  EXPECT_THAT(joined(with(good(), {battery_at(10, "A", 0.0)})),
              HasSubstr("charged_in_reach: A's battery reached 0 % while a charging spot was in reach"));
  Event depleted = exec(12, Kind::execution_ended, "A", "M9", 1, false);
  depleted.reason = "battery_depleted";
  EXPECT_THAT(joined(with(good(), {depleted})), HasSubstr("charged_in_reach"));
}

TEST(Invariants, ABatteryEmptyWhereNothingWasInReachOrAfterAnInjectedDrainIsExcused) {
  Event far = ev(8, Kind::out_of_reach);
  far.robot = "A";
  far.battery = 3.0;
  EXPECT_TRUE(broken(with(good(), {far, battery_at(10, "A", 0.0)})).empty());
  EXPECT_TRUE(broken(with(good(), {named(10, Kind::fault_injected, "A", "drain"), battery_at(10, "A", 0.0)})).empty());
  EXPECT_THAT(joined(with(good(), {named(8, Kind::fault_injected, "A", "drain"), battery_at(10, "A", 0.0)})),
              HasSubstr("charged_in_reach")) << "a drain that left it something to get to a spot with";
  // A drain that left it short on its way to a spot: it did what it could.
  Event to_spot = exec(8.5, Kind::execution_began, "A", "A#1");
  to_spot.name = "lowBattery";
  Event request = ev(8.2, Kind::charge_requested);
  request.robot = "A";
  request.battery = 12.0;
  request.value = 4.0;  // the spot it estimated 4 % away
  EXPECT_TRUE(
    broken(with(good(), {named(8, Kind::fault_injected, "A", "drain"), request, to_spot, battery_at(10, "A", 0.0)})).empty());
  request.value = 14.0;  // it knew the spot beyond its reach, and set off anyway
  EXPECT_THAT(joined(with(good(), {named(8, Kind::fault_injected, "A", "drain"), request, to_spot, battery_at(10, "A", 0.0)})),
              HasSubstr("charged_in_reach"));
  EXPECT_THAT(joined(with(good(), {to_spot, battery_at(10, "A", 0.0)})), HasSubstr("charged_in_reach"))
    << "on its way to a spot without a drain";
  // A drain of at least all it had, noticed a little later.
  Event took_all = named(8, Kind::fault_injected, "A", "drain");
  took_all.value = 40;
  EXPECT_TRUE(broken(with(good(), {battery_at(7, "A", 30.0), took_all, battery_at(10, "A", 0.0)})).empty());
  took_all.value = 20;
  EXPECT_THAT(joined(with(good(), {battery_at(7, "A", 30.0), took_all, battery_at(10, "A", 0.0)})),
              HasSubstr("charged_in_reach"));
  Event stall = named(8, Kind::fault_injected, "A", "stall");
  stall.value = 30;
  EXPECT_TRUE(broken(with(good(), {stall, battery_at(10, "A", 0.0)})).empty());
  // A full charge since the excuse makes the next depletion count again.
  Event charged = ev(9, Kind::charge_ended);
  charged.robot = "A";
  charged.ok = true;
  EXPECT_THAT(joined(with(good(), {far, charged, battery_at(10, "A", 0.0)})), HasSubstr("charged_in_reach"));
}

TEST(Invariants, AUavAirborneWhenTheRunStopsIsAViolation) {
  EXPECT_TRUE(broken(with(good(), {final_state(20, "A", false)})).empty());
  EXPECT_THAT(joined(with(good(), {final_state(20, "A", true)})),
              HasSubstr("grounded_at_end: A is airborne when the run stops"));
}

TEST(Invariants, EveryFailureNamesADocumentedReason) {
  History h = good();
  h[6] = mission(20, Kind::mission_failed, "M1");
  h[6].reason = "no_capable_robot";
  EXPECT_TRUE(broken(h).empty());
  h[6].reason = "gave up";
  EXPECT_THAT(joined(h), HasSubstr("failures_explained: M1 failed with 'gave up', which is no documented reason"));
  Event moved = mission(10, Kind::mission_reallocated, "M1", "A");
  moved.reason = "felt like it";
  EXPECT_THAT(joined(with(good(), {moved})), HasSubstr("failures_explained: M1 was reallocated for 'felt like it'"));
}

TEST(Invariants, AMissionItsExecutorGaveUpIsNotShownRunningPastOneProtocolTimeout) {
  Bounds b;
  // A gives M1 up at 10 (cancelled under it); the owner reallocates only at its watchdog, 45 s later.
  History h = good();
  Event aborted = exec(10, Kind::execution_ended, "A", "M1", 1, false);
  aborted.reason = "cancelled";
  h[5] = aborted;
  h[6] = mission(55, Kind::mission_reallocated, "M1", "A");
  h[6].reason = "owner_timeout";
  h.insert(h.begin() + 7, mission(60, Kind::mission_failed, "M1"));
  h[7].reason = "retry_limit";
  h.back().time = 60;
  EXPECT_THAT(joined(h), HasSubstr("outcomes_heard: M1: A gave auction 1 up at 10.000 (cancelled), but its owner had it "
                                   "running until 55.000"));
  // Heard within the bound: fine.
  h[6].time = 10 + b.outcome_bound() - 1;
  EXPECT_THAT(joined(h), ::testing::Not(HasSubstr("outcomes_heard")));
}

TEST(Invariants, AnOwnerThatOffersTheMissionAgainNoLongerHoldsItRunning) {
  // The owner's journal lost M1's start: restored, it offers M1 under auction 2 and ignores A's stale give-up.
  History h = good();
  Event aborted = exec(10, Kind::execution_ended, "A", "M1", 1, false);
  aborted.reason = "low_battery";
  h[5] = aborted;
  Event again = mission(12, Kind::mission_offered, "M1");
  again.auction = 2;
  h[6] = again;
  h.insert(h.begin() + 7, mission(60, Kind::mission_failed, "M1"));
  h[7].reason = "retry_limit";
  h.back().time = 60;
  EXPECT_THAT(joined(h), ::testing::Not(HasSubstr("outcomes_heard")));
  h[6].auction = 1;  // the same auction: no new word on it
  EXPECT_THAT(joined(h), HasSubstr("outcomes_heard: M1: A gave auction 1 up at 10.000 (low_battery)"));
}

TEST(Invariants, AReservationThatLapsedWithoutTellingTheOwnerIsCaught) {
  History h = good();
  Event lapsed = exec(9, Kind::reservation_lapsed, "A", "M1");
  h.erase(h.begin() + 4, h.begin() + 6);   // A never ran it
  h.insert(h.begin() + 4, lapsed);
  h[5] = mission(70, Kind::mission_reallocated, "M1", "A");
  h[5].reason = "owner_timeout";
  h.insert(h.begin() + 6, mission(80, Kind::mission_cancelled, "M1"));
  h.back().time = 80;
  EXPECT_THAT(joined(h), HasSubstr("outcomes_heard: M1: A gave auction 1 up at 9.000 (no start)"));
}
