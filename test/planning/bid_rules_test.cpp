#include "planning/bid_rules.hpp"

#include "test_models.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro::planning;
using ::testing::HasSubstr;

TEST(BidRules, FiltersByCategoryAndModel) {
  const RobotModel ugv = fixtures::generic_robot();
  EXPECT_EQ(filter_refusal(ugv, {}), std::nullopt);
  EXPECT_EQ(filter_refusal(ugv, {{Category::ugv}, {}}), std::nullopt);
  EXPECT_THAT(filter_refusal(ugv, {{Category::uav}, {}}).value_or(""), HasSubstr("category ugv"));
  EXPECT_THAT(filter_refusal(ugv, {{}, {"p3dx"}}).value_or(""), HasSubstr("model generic_ugv"));
}

TEST(BidRules, ProposesAtTheCostFunctionPrice) {
  Estimate est;
  est.energy = 6.0;
  est.duration = 20.0;
  const BidDecision d = decide_bid(est, 60.0, 100.0, {});
  EXPECT_TRUE(d.propose);
  EXPECT_DOUBLE_EQ(d.price, 0.5 * 6.0 + 0.5 * 0.2);
}

TEST(BidRules, RefusesWhenBatteryOrDeadlineIsShort) {
  Estimate est;
  est.energy = 6.0;
  est.duration = 20.0;
  EXPECT_THAT(decide_bid(est, 5.0, 100.0, {}).refusal, HasSubstr("needs 6.00 % of battery, has 5.00 %"));
  EXPECT_THAT(decide_bid(est, 60.0, 19.0, {}).refusal, HasSubstr("needs 20.00 s, deadline 19.00 s"));
  EXPECT_FALSE(decide_bid(est, 10.0, 100.0, {0.5, 5.0}).propose) << "reserve counts against the level";
  EXPECT_THAT(decide_bid(est, 30.0, 100.0, {0.5, 0.0, 30.0}).refusal, HasSubstr("at or below the low threshold"));
  EXPECT_TRUE(decide_bid(est, 30.5, 100.0, {0.5, 0.0, 30.0}).propose);
  EXPECT_DOUBLE_EQ(decide_bid(est, 5.0, 100.0, {}).short_of_battery, 6.0) << "refused for the battery";
  EXPECT_DOUBLE_EQ(decide_bid(est, 60.0, 19.0, {}).short_of_battery, 0.0) << "refused for the deadline";
  est.feasible = false;
  est.reason = "cannot reach";
  EXPECT_EQ(decide_bid(est, 60.0, 100.0, {}).refusal, "cannot reach");
}

TEST(BidRules, CalibratedRobotsBidOnlyForWorkThatEndsAboveTheLowThreshold) {
  Estimate est;
  est.energy = 6.0;
  est.duration = 20.0;
  const BidParams thesis{0.5, 0.0, 30.0, false}, calibrated{0.5, 0.0, 30.0, true};
  EXPECT_TRUE(decide_bid(est, 35.0, 100.0, thesis).propose) << "the thesis's rule looks at the level only";
  const auto d = decide_bid(est, 35.0, 100.0, calibrated);
  EXPECT_FALSE(d.propose);
  EXPECT_THAT(d.refusal, HasSubstr("it would end at 29.00 %, at or below the low threshold 30.00 %"));
  EXPECT_DOUBLE_EQ(d.short_of_battery, 6.0);
  EXPECT_TRUE(decide_bid(est, 36.5, 100.0, calibrated).propose);
}
