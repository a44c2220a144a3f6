// The battery as the world holds it.

#include "planning/battery_pack.hpp"

#include "test_models.hpp"

#include <gtest/gtest.h>

using namespace hemuro::planning;

TEST(BatteryPack, DrainsByOdometryDeltasAndStaysWithinZeroAndFull) {
  RobotModel m = fixtures::generic_robot();
  m.battery.drive_drain_per_m = 1.0;
  m.battery.drive_drain_per_s = 0.5;
  m.battery.airborne_drain = 2.0;
  BatteryPack pack{m, 50.0};
  EXPECT_DOUBLE_EQ(pack.follow({10.0, 4.0, 1.0}), 10.0 + 2.0 + 2.0);
  EXPECT_DOUBLE_EQ(pack.level(), 36.0);
  EXPECT_DOUBLE_EQ(pack.follow({10.0, 4.0, 1.0}), 0.0) << "only what advanced drains";
  EXPECT_DOUBLE_EQ(pack.drain(100.0), 36.0);
  EXPECT_DOUBLE_EQ(pack.level(), 0.0);
  EXPECT_DOUBLE_EQ(pack.charge(150.0), 100.0);
  EXPECT_DOUBLE_EQ(pack.level(), 100.0);
  EXPECT_DOUBLE_EQ(pack.drain(-5.0), 0.0) << "a negative drain is no charge";
}

TEST(BatteryPack, WithoutAPerMetreDrainTheDriveTaskCostApplies) {
  RobotModel m = fixtures::generic_robot();
  BatteryPack pack{m, 100.0};
  pack.follow({10.0, 0.0, 0.0});
  EXPECT_NEAR(pack.level(), 100.0 - 10.0 * 0.39683, 1e-9);
}
