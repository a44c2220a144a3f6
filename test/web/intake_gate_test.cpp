// The dashboard's intake: each client's missions per second, and the missions added from outside
// that may be open at once, each answered with a message beyond its bound.

#include "web/intake_gate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using ::testing::HasSubstr;

TEST(IntakeGate, AClientGetsItsBurstThenItsRate) {
  web::IntakeGate gate({2.0, 5.0, 1000});
  int admitted = 0;
  for (int i = 0; i < 20; ++i) admitted += !gate.reserve("10.0.0.1", "W" + std::to_string(i), 100.0);
  EXPECT_EQ(admitted, 5) << "the burst, at once";
  const auto why = gate.reserve("10.0.0.1", "W20", 100.0);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("at most 2 missions per second (5 at once) may be added from one client"));
  EXPECT_THAT(*why, HasSubstr("try again in 0.5 s"));
  EXPECT_FALSE(gate.reserve("10.0.0.2", "W21", 100.0)) << "another client has its own";
  EXPECT_FALSE(gate.reserve("10.0.0.1", "W22", 100.5)) << "one more after half a second";
  EXPECT_TRUE(gate.reserve("10.0.0.1", "W23", 100.5));
  int later = 0;
  for (int i = 0; i < 20; ++i) later += !gate.reserve("10.0.0.1", "X" + std::to_string(i), 110.0);
  EXPECT_EQ(later, 5) << "refilled up to the burst, not beyond";
  EXPECT_EQ(gate.open(), 5u + 1u + 1u + 5u);
}

TEST(IntakeGate, OpenMissionsAreBoundedUntilTheyEnd) {
  web::IntakeGate gate({1000.0, 1000.0, 3});
  for (const char* id : {"W1", "W2", "W3"}) EXPECT_FALSE(gate.reserve("c", id, 0.0));
  const auto why = gate.reserve("c", "W4", 0.0);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("at most 3 missions added from outside may be open at once (3 are)"));
  history::Event done;
  done.kind = history::Kind::mission_completed;
  done.mission = "W2";
  gate.observe(done);
  history::Event other;
  other.kind = history::Kind::mission_started;
  other.mission = "W1";
  gate.observe(other);
  EXPECT_EQ(gate.open(), 2u);
  EXPECT_FALSE(gate.reserve("c", "W4", 0.0));
  gate.release("W4");  // its owner refused it
  gate.release("M01"); // not one of the gate's: nothing changes
  EXPECT_EQ(gate.open(), 2u);
  EXPECT_THROW(web::IntakeGate({0.0, 5.0, 1}), std::invalid_argument);
}
