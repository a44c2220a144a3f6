#include "planning/cost.hpp"
#include "planning/estimate.hpp"

#include "test_models.hpp"

#include <gtest/gtest.h>

using namespace hemuro::planning;

namespace {

Plan plan_of(const RobotModel& model, TaskRequest request, Position base = {}) {
  return std::get<Plan>(decompose(model, request, base));
}

} // namespace

TEST(Estimate, GenericDeliveryIsDistanceTimesCostFactorPlusTable2) {
  const RobotModel model = fixtures::generic_robot();
  const Plan plan = plan_of(model, {"deliverSmallSample", {{"A", {3, 4, 0}}, {"B", {3, 10, 0}}}});
  const StartState start{{0, 0, 0}};
  const auto legs = motion_legs(plan, start);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_EQ(legs[0].step, 0u);
  EXPECT_EQ(legs[1].from, (Position{3, 4, 0}));
  const Estimate est = estimate(model, plan, start, straight_line_lengths(legs));
  ASSERT_TRUE(est.feasible);
  // 5 m + 6 m at 0.39683 %/m, plus pickUp and dropOff at 1 % each.
  EXPECT_NEAR(est.energy, 11 * 0.39683 + 2.0, 1e-9);
  // 11 m at 1 m/s plus 2 s + 2 s (thesis Table 2).
  EXPECT_NEAR(est.duration, 11.0 + 4.0, 1e-9);
  EXPECT_NEAR(est.energy_from(2), 6 * 0.39683 + 1.0, 1e-9);
}

TEST(Estimate, CalibratedEstimatesTravelAtTheSpeedLimitAndDrainAsTheBattery) {
  RobotModel model = fixtures::generic_robot();
  model.motion.max_speed = 0.5;
  model.battery.drive_drain_per_m = 0.0;
  model.battery.drive_drain_per_s = 0.2;
  const RobotModel calibrated = calibrated_estimates(model);
  const Plan plan = plan_of(calibrated, {"deliverSmallSample", {{"A", {3, 4, 0}}, {"B", {3, 10, 0}}}});
  const StartState start{{0, 0, 0}};
  const Estimate est = estimate(calibrated, plan, start, straight_line_lengths(motion_legs(plan, start)));
  // 11 m at 0.5 m/s draining 0.2 %/s, plus pickUp and dropOff (1 % and 2 s each).
  EXPECT_NEAR(est.duration, 22.0 + 4.0, 1e-9);
  EXPECT_NEAR(est.energy, 22.0 * 0.2 + 2.0, 1e-9);
  // A drain per metre left to the drive task's cost is kept as it is, and added to.
  model.battery.drive_drain_per_m = -1.0;
  const RobotModel per_m = calibrated_estimates(model);
  EXPECT_NEAR(drive_cost_per_m(per_m), 0.39683 + 0.2 / 0.5, 1e-9);
  EXPECT_NEAR(per_m.battery.drive_drain_per_m, 0.39683, 1e-9) << "the battery's own drain stays pinned";
}

TEST(Estimate, PlannedPathLengthsReplaceTheStraightLine) {
  const RobotModel model = fixtures::generic_robot();
  const Plan plan = plan_of(model, {"inspectPlace", {{"A", {10, 0, 0}}}});
  const Estimate est = estimate(model, plan, StartState{}, {LegLength{true, 17.5, {}}});
  EXPECT_NEAR(est.energy, 17.5 * 0.39683 + 1.0, 1e-9);
  EXPECT_NEAR(est.duration, 17.5 + 1.0, 1e-9);
}

TEST(Estimate, UnreachableLegMakesThePlanInfeasible) {
  const RobotModel model = fixtures::generic_robot();
  const Plan plan = plan_of(model, {"inspectPlace", {{"Vault", {10, 0, 0}}}});
  const Estimate est = estimate(model, plan, StartState{}, {LegLength{false, 0, "goal inside an obstacle"}});
  EXPECT_FALSE(est.feasible);
  EXPECT_EQ(est.reason, "step 1 'goTo' cannot reach Vault: goal inside an obstacle");
}

TEST(Estimate, UavPaysPerSecondAirborneAndForClimbing) {
  const RobotModel model = fixtures::clover();
  const Plan plan = plan_of(model, {"checkPosition", {{"P", {8, 0, 0}}}}, Position{0, 0, 0});
  const StartState start{{0, 0, 0}};
  const auto legs = motion_legs(plan, start);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_TRUE(legs[0].airborne);
  EXPECT_EQ(legs[0].from, (Position{0, 0, 2}));
  EXPECT_EQ(legs[0].to, (Position{8, 0, 2}));
  EXPECT_EQ(legs[1].to, (Position{0, 0, 2}));
  const Estimate est = estimate(model, plan, start, straight_line_lengths(legs));
  const double drain = 100.0 / 300.0;
  // arm 1 %/1 s; takeOff 2 m climb = 2 % over 10 s airborne; 2 x 8 m at 0.8 m/s = 20 s airborne; land 1 %/3 s airborne.
  const double expected_energy = 1 + (2 + 10 * drain) + 20 * drain + (1 + 3 * drain);
  EXPECT_NEAR(est.energy, expected_energy, 1e-9);
  EXPECT_NEAR(est.duration, 1 + 10 + 20 + 3, 1e-9);
}

TEST(Estimate, ChargeStepTakesTheTimeToFill) {
  const RobotModel model = fixtures::generic_robot();
  const Plan plan = plan_of(model, {"lowBattery", {{"Spot", {10, 0, 0}}}});
  StartState start{{0, 0, 0}};
  start.battery = 40.0;
  const Estimate est = estimate(model, plan, start, straight_line_lengths(motion_legs(plan, start)));
  const double arrive_level = 40.0 - 10 * 0.39683;
  EXPECT_NEAR(est.steps[1].duration, (100.0 - arrive_level) / 10.0, 1e-9);
  EXPECT_NEAR(est.steps[1].energy, 0.0, 1e-12);
}

TEST(Cost, EnergyAndTimeWeightedByAlpha) {
  EXPECT_DOUBLE_EQ(price(4.0, 25.0, 50.0, 0.5), 0.5 * 4.0 + 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(price(4.0, 25.0, 50.0, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(price(4.0, 25.0, 50.0, 0.0), 0.5);
}
