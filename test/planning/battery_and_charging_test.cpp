#include "planning/battery_rule.hpp"
#include "planning/charging.hpp"

#include <gtest/gtest.h>

using namespace hemuro::planning;

TEST(BatteryRule, LowThresholdIsInclusive) {
  const BatteryRule rule{30.0};
  EXPECT_EQ(check_battery(30.0, 1.0, 0.0, rule), BatteryVerdict::low);
  EXPECT_EQ(check_battery(30.01, 1.0, 0.0, rule), BatteryVerdict::ok);
}

TEST(BatteryRule, ReachPlusRemainingMissionAboveLevelMeansGoNow) {
  const BatteryRule rule{30.0};
  EXPECT_EQ(check_battery(50.0, 20.0, 25.0, rule), BatteryVerdict::ok);
  EXPECT_EQ(check_battery(50.0, 20.0, 30.01, rule), BatteryVerdict::cannot_finish);
  EXPECT_EQ(check_battery(50.0, 51.0, 0.0, rule), BatteryVerdict::cannot_finish) << "idle but too far from any charger";
}

TEST(BatteryRule, AnIdleRobotShortForTheWorkItDeclinedChargesBetweenMissions) {
  const BatteryRule rule{30.0};
  EXPECT_EQ(check_battery(45.0, 2.0, 0.0, rule, 15.0), BatteryVerdict::short_for_work) << "45 - 15 ends at the threshold";
  EXPECT_EQ(check_battery(45.0, 2.0, 0.0, rule, 14.0), BatteryVerdict::ok);
  EXPECT_EQ(check_battery(45.0, 2.0, 0.0, rule), BatteryVerdict::ok) << "nothing declined";
  EXPECT_EQ(check_battery(45.0, 2.0, 5.0, rule, 20.0), BatteryVerdict::ok) << "busy: the running mission decides";
  EXPECT_EQ(to_string(BatteryVerdict::short_for_work), "short_for_work");
}

TEST(Charging, SpotCompatibilityByCategoryAndModel) {
  SpotSpec ugv_spot{"S1", {}, {Category::ugv}, {}, 0};
  SpotSpec p3dx_only{"S2", {}, {Category::ugv}, {"p3dx"}, 0};
  EXPECT_TRUE(spot_accepts(ugv_spot, Category::ugv, "rosbot2"));
  EXPECT_FALSE(spot_accepts(ugv_spot, Category::uav, "clover"));
  EXPECT_TRUE(spot_accepts(p3dx_only, Category::ugv, "p3dx"));
  EXPECT_FALSE(spot_accepts(p3dx_only, Category::ugv, "rosbot2"));
}

TEST(Charging, RobotTakesTheNearestSpotTiesToTheEarliest) {
  EXPECT_DOUBLE_EQ(spot_offer_cost(1.0, {0, 0, 0}, {3, 4, 7}), 6.0) << "planar distance plus fixed cost";
  std::vector<SpotOffer> offers{{"CS2", "far", {}, 9.0, 1}, {"CS1", "near", {}, 4.0, 2}, {"CS3", "near-late", {}, 4.0, 3}};
  auto chosen = choose_spot(offers);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->spot, "near");
  EXPECT_FALSE(choose_spot({}));
}

TEST(SpotReservation, ReserveArriveRelease) {
  SpotReservation spot;
  EXPECT_TRUE(spot.reserve("Thor", "r1", 60.0));
  EXPECT_FALSE(spot.reserve("Zeus", "r2", 60.0)) << "one robot per spot";
  EXPECT_FALSE(spot.arrive("r2")) << "only the holder may arrive";
  EXPECT_TRUE(spot.arrive("r1"));
  EXPECT_EQ(spot.state(), SpotReservation::State::occupied);
  EXPECT_FALSE(spot.expire(1e9)) << "an occupied spot does not expire";
  EXPECT_FALSE(spot.release("r2"));
  EXPECT_TRUE(spot.release("r1"));
  EXPECT_EQ(spot.state(), SpotReservation::State::free);
  EXPECT_TRUE(spot.reserve("Zeus", "r2", 10.0));
}

TEST(SpotReservation, ExpiresWhenTheRobotNeverArrives) {
  SpotReservation spot;
  ASSERT_TRUE(spot.reserve("Thor", "r1", 60.0));
  EXPECT_FALSE(spot.expire(59.9));
  EXPECT_TRUE(spot.expire(60.0));
  EXPECT_EQ(spot.state(), SpotReservation::State::free);
  EXPECT_FALSE(spot.arrive("r1")) << "a late robot must request again";
}
