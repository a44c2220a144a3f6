#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/ground_planner.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <thread>

namespace hemuro::physics {
namespace {

using test::WorldBuilder;

std::shared_ptr<const GroundMap> map_of(const StaticWorld& world, double clearance, double resolution = 0.05) {
  SlabRaster slab;
  slab.resolution = resolution;
  slab.padding = 0.0;
  auto obstacles = std::make_shared<const OccupancyGrid>(rasterise_slab(world, slab));
  auto distance = std::make_shared<const std::vector<float>>(obstacle_distance(*obstacles));
  return GroundMap::build(obstacles, distance, clearance, 0.1);
}

// A closed 20 x 10 m room with walls 0.1 m thick, optionally split at x = 10.
test::WorldBuilder room(bool split = false, double gap_low = 0.0, double gap_high = 0.0) {
  WorldBuilder builder;
  builder.floor().wall_x(0, 20, 0).wall_x(0, 20, 10).wall_y(0, 10, 0).wall_y(0, 10, 20);
  if (split) {
    if (gap_high > gap_low) {
      builder.wall_y(0, gap_low, 10).wall_y(gap_high, 10, 10);
    } else {
      builder.wall_y(0, 10, 10);
    }
  }
  return builder;
}

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

TEST(GridPlanner, OpenGridGivesTheStraightLine) {
  auto world = room().build();
  GridPlanner planner(map_of(*world, 0.3));
  const Vec2 from(1.23, 1.71), to(18.4, 8.66);
  const GridPath path = planner.plan(from, to);
  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_NEAR(path.length, (to - from).norm(), 0.05);
  EXPECT_EQ(path.points.front(), from);
  EXPECT_EQ(path.points.back(), to);
  EXPECT_NEAR(path.length, polyline_length(path.points), 1e-9);
}

TEST(GridPlanner, GoesAroundAWallByTheKnownDetour) {
  // A wall at x = 10 from y = 0 to y = 7 leaves a 3 m gap at the top: from (5, 2) to (15, 2)
  // the shortest way touches the inflated wall end at (10, 7 + clearance).
  const double clearance = 0.3;
  auto world = room().wall_y(0, 7, 10).build();
  GridPlanner planner(map_of(*world, clearance));
  const GridPath path = planner.plan(Vec2(5, 2), Vec2(15, 2));
  ASSERT_TRUE(path.found) << path.reason;
  const double corner_y = 7.0 + clearance;
  const double detour = 2.0 * std::hypot(5.0 - 0.05, corner_y - 2.0); // the wall is 0.1 m thick
  EXPECT_GT(path.length, detour - 0.05);
  EXPECT_LT(path.length, detour * 1.02);
  for (std::size_t i = 1; i < path.points.size(); ++i) EXPECT_TRUE(planner.line_of_sight(path.points[i - 1], path.points[i]));
}

TEST(GridPlanner, PathKeepsItsClearanceFromWalls) {
  const double clearance = 0.35;
  auto world = room(true, 4.0, 5.0).build(); // a 1 m door at x = 10
  auto map = map_of(*world, clearance);
  GridPlanner planner(map);
  const GridPath path = planner.plan(Vec2(3, 8), Vec2(17, 2));
  ASSERT_TRUE(path.found) << path.reason;
  // Every point of the path keeps the clearance, less the cell error (half a diagonal each way), from the walls.
  const Eigen::AlignedBox2d jambs[] = {{Vec2(9.95, 0.0), Vec2(10.05, 4.0)}, {Vec2(9.95, 5.0), Vec2(10.05, 10.0)}};
  double closest = 1e9;
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    for (double t = 0.0; t <= 1.0; t += 0.005) {
      const Vec2 p = path.points[i - 1] + t * (path.points[i] - path.points[i - 1]);
      for (const auto& jamb : jambs) closest = std::min(closest, std::sqrt(jamb.squaredExteriorDistance(p)));
    }
  }
  EXPECT_GT(closest, clearance - 0.05 * std::sqrt(2.0));
  EXPECT_LT(closest, clearance + 0.1); // it does go through the door, close to a jamb
}

TEST(GridPlanner, DetectsAnUnreachableGoal) {
  auto world = room(true).build();
  GridPlanner planner(map_of(*world, 0.3));
  const GridPath path = planner.plan(Vec2(5, 5), Vec2(15, 5));
  EXPECT_FALSE(path.found);
  EXPECT_NE(path.reason.find("no path"), std::string::npos) << path.reason;

  const GridPath inside = planner.plan(Vec2(5, 5), Vec2(10.0, 5));
  EXPECT_FALSE(inside.found);
  EXPECT_NE(inside.reason.find("inside an obstacle"), std::string::npos) << inside.reason;

  const GridPath outside = planner.plan(Vec2(5, 5), Vec2(50, 5));
  EXPECT_FALSE(outside.found);
  EXPECT_NE(outside.reason.find("outside the map"), std::string::npos) << outside.reason;
}

TEST(GridPlanner, DoorTooNarrowForTheRobotIsUnreachable) {
  auto world = room(true, 4.0, 4.5).build(); // a 0.5 m gap
  GridPlanner narrow(map_of(*world, 0.3));
  EXPECT_FALSE(narrow.plan(Vec2(5, 5), Vec2(15, 5)).found);
  GridPlanner small(map_of(*world, 0.15));
  EXPECT_TRUE(small.plan(Vec2(5, 5), Vec2(15, 5)).found);
}

TEST(GridPlanner, StampedDiscsAreAvoided) {
  auto world = room().build();
  GridPlanner planner(map_of(*world, 0.3));
  planner.stamp_disc(Vec2(10, 5), 1.0);
  const GridPath path = planner.plan(Vec2(5, 5), Vec2(15, 5));
  ASSERT_TRUE(path.found);
  EXPECT_GT(path.length, 10.1);
  for (std::size_t i = 1; i < path.points.size(); ++i)
    for (double t = 0.0; t <= 1.0; t += 0.02) {
      const Vec2 p = path.points[i - 1] + t * (path.points[i] - path.points[i - 1]);
      EXPECT_GT((p - Vec2(10, 5)).norm(), 0.95);
    }
  planner.clear_stamps();
  EXPECT_NEAR(planner.plan(Vec2(5, 5), Vec2(15, 5)).length, 10.0, 1e-9);
}

TEST(GoalField, CostsMatchAStarAndReachability) {
  auto world = room(true, 4.0, 5.0).build();
  auto map = map_of(*world, 0.3);
  GridPlanner planner(map);
  GoalField field(map, map->blocked.cell_of(Vec2(17, 2)));
  const double octile_lower_bound = (Vec2(17, 2) - Vec2(3, 8)).norm();
  const double cost = field.cost(map->blocked.cell_of(Vec2(3, 8)));
  EXPECT_GT(cost, octile_lower_bound);
  std::vector<Vec2> cells;
  field.descend(map->blocked.cell_of(Vec2(3, 8)), cells);
  ASSERT_FALSE(cells.empty());
  EXPECT_NEAR(polyline_length(cells), cost, 1e-3 * cost); // diagonal steps cost 41/29, not sqrt(2)
  planner.smooth(cells);
  EXPECT_NEAR(polyline_length(cells), planner.plan(map->blocked.centre(map->blocked.cell_of(Vec2(3, 8))),
                                                   map->blocked.centre(map->blocked.cell_of(Vec2(17, 2)))).length,
              0.1);

  auto split = room(true).build();
  auto split_map = map_of(*split, 0.3);
  GoalField unreachable(split_map, split_map->blocked.cell_of(Vec2(15, 5)));
  EXPECT_TRUE(std::isinf(unreachable.cost(split_map->blocked.cell_of(Vec2(5, 5)))));
  EXPECT_TRUE(std::isfinite(unreachable.cost(split_map->blocked.cell_of(Vec2(18, 8)))));
}

TEST(GroundPlanner, EstimateIsThePlannedLengthAndIsCached) {
  auto world = room(true, 4.0, 5.0).build();
  GroundPlanner ground(compile_world(world), GroundPlannerOptions{});
  const auto map = ground.map_for(0.25, 0.3, 0.0);
  EXPECT_EQ(ground.map_for(0.25, 0.3, 0.0), map);
  const Vec2 from(3, 8), to(17, 8);
  const PathEstimate first = ground.estimate(map, from, to);
  ASSERT_TRUE(first.reachable) << first.reason;
  const GridPath planned = ground.plan(map, from, to);
  ASSERT_TRUE(planned.found);
  EXPECT_NEAR(first.length, planned.length, 0.02 * planned.length);
  EXPECT_GT(first.length, (to - from).norm() + 1.0); // down to the door at y 4..5 and back up
  const PathEstimate second = ground.estimate(map, from, to);
  EXPECT_EQ(second.length, first.length);
  EXPECT_EQ(ground.stats().estimate_hits, 1u);
  // Another start to the same goal reuses the goal's field.
  ground.estimate(map, Vec2(2, 2), to);
  EXPECT_EQ(ground.stats().fields_built, 1u);

  const PathEstimate wall = ground.estimate(map, from, Vec2(10.0, 8));
  EXPECT_FALSE(wall.reachable);
  EXPECT_EQ(wall.reason.rfind("unreachable: ", 0), 0u);
}

TEST(GroundPlanner, GoalFieldsAreSharedByEveryRunOfTheCompiledWorld) {
  auto compiled = compile_world(room(true, 4.0, 5.0).build());
  GroundPlanner first(compiled, GroundPlannerOptions{});
  GroundPlanner second(compiled, GroundPlannerOptions{});
  const auto map = first.map_for(0.25, 0.3, 0.0);
  ASSERT_EQ(second.map_for(0.25, 0.3, 0.0), map);
  const Vec2 to(17, 8);
  const PathEstimate a = first.estimate(map, Vec2(3, 8), to);
  const PathEstimate b = second.estimate(map, Vec2(3, 8), to);
  ASSERT_TRUE(a.reachable);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(first.stats().fields_built + second.stats().fields_built, 1u);

  // Threads asking for a new goal at once build its field once and read the same costs.
  std::vector<std::unique_ptr<GroundPlanner>> planners;
  for (int i = 0; i < 4; ++i) planners.push_back(std::make_unique<GroundPlanner>(compiled, GroundPlannerOptions{}));
  std::vector<double> lengths(planners.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < planners.size(); ++i)
    threads.emplace_back([&, i] {
      planners[i]->map_for(0.25, 0.3, 0.0);
      lengths[i] = planners[i]->estimate(map, Vec2(2, 2), Vec2(18, 2)).length;
    });
  for (auto& t : threads) t.join();
  std::size_t built = 0;
  for (const auto& p : planners) built += p->stats().fields_built;
  EXPECT_EQ(built, 1u);
  for (double length : lengths) EXPECT_EQ(length, lengths.front());
}

} // namespace
} // namespace hemuro::physics
