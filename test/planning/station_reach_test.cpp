// Which stations a battery check prices (planning/station_reach.hpp): the few that the straight lines
// make nearest, then only those the priced reach leaves in doubt; the reach is what pricing every
// station would give.

#include "planning/station_reach.hpp"
#include "test/planning/test_models.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <variant>

namespace hemuro::planning {
namespace {

const RobotModel model = fixtures::generic_robot(); // goTo: 0.39683 %/m

Plan to_station(const Position& at) {
  return std::get<Plan>(decompose(model, {"lowBattery", {{"S", at}}}, Position{}, false));
}

TEST(StationReach, TheBoundIsTheEnergyOverTheStraightLineAndNeverAboveAPricedPath) {
  const StartState start{{0, 0, 0}, false, false, 80.0};
  const Plan plan = to_station({3, 4, 0});
  EXPECT_NEAR(reach_bound(model, plan, start), 5.0 * 0.39683, 1e-9);
  EXPECT_NEAR(reach_energy(model, plan, start, {LegLength{true, 7.5, {}}}), 7.5 * 0.39683, 1e-9);
  EXPECT_TRUE(std::isinf(reach_energy(model, plan, start, {LegLength{false, 0, "no path"}})));
}

TEST(StationReach, TheThreeNearestByTheStraightLineArePricedFirstInTheirOrder) {
  EXPECT_EQ(stations_to_price_first({9, 1, 7, 3, 2}), (std::vector<std::size_t>{1, 3, 4}));
  EXPECT_EQ(stations_to_price_first({5, 5}), (std::vector<std::size_t>{0, 1})); // fewer than three: all
  EXPECT_EQ(stations_to_price_first({4, 4, 4, 4}), (std::vector<std::size_t>{0, 1, 2})); // ties: the first ones
}

TEST(StationReach, ThenOnlyThoseWhoseStraightLineBeatsTheBestPricedReach) {
  const std::vector<double> bounds = {9, 1, 7, 3, 2};
  std::vector<bool> priced = {false, true, false, true, true};
  EXPECT_TRUE(stations_to_price_next(bounds, priced, 6.5).empty()); // the nearest's wall detour stays under 7
  EXPECT_EQ(stations_to_price_next(bounds, priced, 8.0), (std::vector<std::size_t>{2}));
  EXPECT_EQ(stations_to_price_next(bounds, priced, std::numeric_limits<double>::infinity()),
            (std::vector<std::size_t>{0, 2})); // none of the first was reachable
}

TEST(StationReach, PricingInTwoRoundsFindsTheReachThatPricingEveryStationGives) {
  // Stations around the robot; walls make some paths far longer than their straight lines.
  const StartState start{{0, 0, 0}, false, false, 80.0};
  const std::vector<Position> at = {{2, 0, 0}, {0, 3, 0}, {-4, 0, 0}, {0, -5, 0}, {6, 6, 0}, {-9, 0, 0}};
  for (const std::vector<double>& detour : {std::vector<double>{10, 1, 1, 1, 1, 1}, {30, 20, 1, 1, 1, 1},
                                            {1, 1, 1, 1, 1, 1}, {50, 50, 50, 1.5, 1, 1}}) {
    std::vector<Plan> plans;
    std::vector<double> bounds, exact;
    for (std::size_t i = 0; i < at.size(); ++i) {
      plans.push_back(to_station(at[i]));
      bounds.push_back(reach_bound(model, plans[i], start));
      exact.push_back(reach_energy(model, plans[i], start,
                                   {LegLength{true, detour[i] * std::hypot(at[i].x, at[i].y), {}}}));
    }
    std::vector<bool> priced(at.size(), false);
    double reach = std::numeric_limits<double>::infinity();
    for (auto which = stations_to_price_first(bounds); !which.empty();
         which = stations_to_price_next(bounds, priced, reach))
      for (std::size_t i : which) {
        priced[i] = true;
        reach = std::min(reach, exact[i]);
      }
    EXPECT_DOUBLE_EQ(reach, *std::min_element(exact.begin(), exact.end()));
  }
}

} // namespace
} // namespace hemuro::planning
