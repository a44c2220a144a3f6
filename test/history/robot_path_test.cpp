#include "history/robot_path.hpp"

#include <gtest/gtest.h>

using namespace hemuro;
using planning::Position;

TEST(RobotPath, KeepsTheCornersAndDropsThePointsOnStraightStretches) {
  // A grid path: 1 cm steps east for 2 m, then north for 1 m, with 1 cm of jitter.
  std::vector<Position> grid;
  for (int i = 0; i <= 200; ++i) grid.push_back({i * 0.01, (i % 2) * 0.01, 0.0});
  for (int j = 1; j <= 100; ++j) grid.push_back({2.0, j * 0.01, 0.0});
  const auto back = history::path_of_detail(history::path_detail(grid));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 3u);
  EXPECT_EQ(back->front(), (Position{0, 0, 0}));
  EXPECT_NEAR((*back)[1].x, 2.0, 0.011);
  EXPECT_NEAR((*back)[1].y, 0.0, 0.011);
  EXPECT_EQ(back->back(), (Position{2.0, 1.0, 0.0}));
}

TEST(RobotPath, RoundsToTheCentimetreAndCarriesShortPathsWhole) {
  const auto back = history::path_of_detail(history::path_detail({{1.234, -5.678, 0.5}, {3.0, 4.0, 0.0}}));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->size(), 2u);
  EXPECT_DOUBLE_EQ(back->front().x, 1.23);
  EXPECT_DOUBLE_EQ(back->front().y, -5.68);
  EXPECT_EQ(history::path_detail({}), "[]");
  EXPECT_TRUE(history::path_of_detail("[]")->empty());
}

TEST(RobotPath, ADetailThatIsNoPathIsRefused) {
  EXPECT_FALSE(history::path_of_detail(""));
  EXPECT_FALSE(history::path_of_detail("{}"));
  EXPECT_FALSE(history::path_of_detail("[[1,2]]"));
  EXPECT_FALSE(history::path_of_detail("[[1,2,\"z\"]]"));
}
