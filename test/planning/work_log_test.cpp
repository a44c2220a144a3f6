// A robot's work log: what a restarted agent learns from its journal.

#include "planning/work_log.hpp"

#include <gtest/gtest.h>

using namespace hemuro::planning;
using K = WorkRecord::Kind;

namespace {

WorkRecord record(K kind, std::string mission, bool ok = true) {
  return {kind, std::move(mission), 1, "Owner", ok, FailureReason::failure, "", 2.5};
}

} // namespace

TEST(WorkLog, RunningWithoutAnEndIsInterruptedAndAnEndWaitsForItsAcknowledgement) {
  const auto s = replay({record(K::running, "M1"), record(K::running, "M2"), record(K::ended, "M2")});
  ASSERT_EQ(s.interrupted.size(), 1u);
  EXPECT_EQ(s.interrupted[0].mission, "M1");
  ASSERT_EQ(s.unacknowledged.size(), 1u);
  EXPECT_EQ(s.unacknowledged[0].mission, "M2");
  EXPECT_TRUE(s.acknowledged.empty());
}

TEST(WorkLog, AnAcknowledgementEndsAMissionEvenWhenItsEndRecordWasLost) {
  // running M1, [ended M1 damaged], acknowledged M1: it ended, and its owner booked the outcome.
  const auto s = replay({record(K::running, "M1"), record(K::acknowledged, "M1")});
  EXPECT_TRUE(s.interrupted.empty()) << "not reported failed as if it had been running";
  EXPECT_TRUE(s.unacknowledged.empty());
  ASSERT_EQ(s.acknowledged.size(), 1u);
  EXPECT_TRUE(s.acknowledged[0].ok) << "the outcome, for an owner that asks again";
  EXPECT_DOUBLE_EQ(s.acknowledged[0].execution_time, 2.5);
}

TEST(WorkLog, EveryRecordSurvivesItsTextForm) {
  WorkRecord r{K::ended, "M\t1", 7, "Own\\er", false, FailureReason::low_battery, "line\nbreak", 1.0 / 3.0};
  const auto back = decode_work(encode(r));
  ASSERT_TRUE(std::holds_alternative<WorkRecord>(back));
  const auto& b = std::get<WorkRecord>(back);
  EXPECT_EQ(b.mission, r.mission);
  EXPECT_EQ(b.owner, r.owner);
  EXPECT_EQ(b.detail, r.detail);
  EXPECT_EQ(b.reason, r.reason);
  EXPECT_EQ(b.execution_time, r.execution_time);
  EXPECT_TRUE(std::holds_alternative<std::string>(decode_work("garbage")));
}

TEST(WorkLog, TheMissionsADamagedStretchMayHaveEndedAreThoseOpenWithNothingAfterIt) {
  // running M1, running M2, [damaged], ended M2: M1 may have ended in the damaged stretch; M2 did after it.
  const std::vector<WorkRecord> records{record(K::running, "M1"), record(K::running, "M2"), record(K::ended, "M2")};
  EXPECT_EQ(open_before(records, 2), std::vector<std::string>{"M1"});
  EXPECT_EQ(open_before(records, 0), std::vector<std::string>{}) << "every open mission has records after it";
}
