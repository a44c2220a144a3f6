// Ground planning through a road map (navigation/road_map.hpp): its estimates against the fine grid's
// route on the project's worlds and the generated 100 m warehouse, its routes, and its fields shared
// between threads.

#include "bench/generated_warehouse.hpp"
#include "physics/compiled_world.hpp"
#include "physics/navigation/ground_planner.hpp"
#include "physics/navigation/road_map.hpp"
#include "test/physics/project_assets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

namespace hemuro::physics {
namespace {

// The error an estimate through the road map may have against the smoothed fine-grid route, as
// docs/design.md states it: at most 8 % + 0.3 m longer, 5 % + 0.1 m shorter (the grid's route, smoothed
// greedily, is not the shortest either), 1 % longer on average.
constexpr double kLongerBy = 0.08, kLongerPlus = 0.3, kShorterBy = 0.05, kShorterPlus = 0.1, kMeanError = 0.01;

struct Accuracy {
  int pairs = 0;
  double mean = 0.0, worst_longer = 0.0, worst_shorter = 0.0; // relative
};

// Estimates through the road map of a robot of `radius` between free points of `world` (its named positions and
// seeded random ones), against the A* route on the same map.
Accuracy measure(std::shared_ptr<const StaticWorld> world, double radius, int random_points) {
  GroundPlannerOptions roads;
  roads.field_cells = 0; // every map through a road map
  GroundPlanner planner(compile_world(world), roads);
  const auto map = planner.map_for(radius, 0.3, 0.0);
  EXPECT_TRUE(planner.has_roads(map));
  const OccupancyGrid& grid = planner.map(map).blocked;
  std::vector<Vec2> points;
  for (const auto& [name, at] : world->waypoints)
    if (!grid.occupied(grid.cell_of(at.head<2>()))) points.push_back(at.head<2>());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(grid.origin().x(), grid.origin().x() + grid.width() * grid.resolution());
  std::uniform_real_distribution<double> y(grid.origin().y(), grid.origin().y() + grid.height() * grid.resolution());
  while (static_cast<int>(points.size()) < random_points + static_cast<int>(world->waypoints.size())) {
    const Vec2 p(x(rng), y(rng));
    if (!grid.occupied(grid.cell_of(p))) points.push_back(p);
  }
  Accuracy out;
  for (std::size_t a = 0; a < points.size(); ++a)
    for (std::size_t b = 0; b < points.size(); b += 4) {
      if (a == b) continue;
      const GridPath fine = planner.planner(map).plan(points[a], points[b]);
      const PathEstimate estimate = planner.estimate(map, points[a], points[b]);
      EXPECT_EQ(estimate.reachable, fine.found) << points[a].transpose() << " -> " << points[b].transpose();
      if (!fine.found || !estimate.reachable) continue;
      const double error = (estimate.length - fine.length) / std::max(fine.length, 1e-9);
      EXPECT_LE(estimate.length, fine.length * (1 + kLongerBy) + kLongerPlus)
        << points[a].transpose() << " -> " << points[b].transpose() << ": route " << fine.length;
      EXPECT_GE(estimate.length, fine.length * (1 - kShorterBy) - kShorterPlus)
        << points[a].transpose() << " -> " << points[b].transpose() << ": route " << fine.length;
      ++out.pairs;
      out.mean += error;
      out.worst_longer = std::max(out.worst_longer, error);
      out.worst_shorter = std::min(out.worst_shorter, error);
    }
  out.mean /= std::max(out.pairs, 1);
  return out;
}

void expect_within_the_stated_error(const Accuracy& accuracy, const std::string& what) {
  EXPECT_GT(accuracy.pairs, 100) << what;
  EXPECT_LT(accuracy.mean, kMeanError) << what;
  std::printf("%s: %d pairs, mean %+.2f %%, worst %+.2f %% / %+.2f %%\n", what.c_str(), accuracy.pairs,
              100 * accuracy.mean, 100 * accuracy.worst_longer, 100 * accuracy.worst_shorter);
}

TEST(RoadMap, EstimatesInTheHospitalStayWithinTheStatedErrorOfTheFineGridRoute) {
  const auto hospital = test::project_world("hospital");
  for (double radius : {0.15, 0.3}) expect_within_the_stated_error(measure(hospital, radius, 40), "hospital");
}

TEST(RoadMap, EstimatesInTheWarehouseStayWithinTheStatedErrorOfTheFineGridRoute) {
  expect_within_the_stated_error(measure(test::project_world("warehouse"), 0.2, 40), "warehouse");
}

TEST(RoadMap, EstimatesInTheGenerated100MetreWarehouseStayWithinTheStatedErrorOfTheFineGridRoute) {
  expect_within_the_stated_error(measure(bench::generated_warehouse(), 0.25, 24), "generated warehouse");
}

// Random free points of a map, seeded.
std::vector<Vec2> free_points(const OccupancyGrid& grid, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(grid.origin().x(), grid.origin().x() + grid.width() * grid.resolution());
  std::uniform_real_distribution<double> y(grid.origin().y(), grid.origin().y() + grid.height() * grid.resolution());
  std::vector<Vec2> points;
  while (static_cast<int>(points.size()) < count) {
    const Vec2 p(x(rng), y(rng));
    if (!grid.occupied(grid.cell_of(p))) points.push_back(p);
  }
  return points;
}

TEST(RoadMap, ALargeMapRoutesThroughItsRoadsAndTheRoutesAreDrivableAndShort) {
  GroundPlanner planner(compile_world(bench::generated_warehouse()), GroundPlannerOptions{});
  const auto map = planner.map_for(0.25, 0.3, 0.0);
  ASSERT_TRUE(planner.has_roads(map)); // 4 M cells, over the default field_cells
  const auto points = free_points(planner.map(map).blocked, 12, 5);
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    const GridPath route = planner.route(map, points[i], points[i + 1]);
    const GridPath fine = planner.planner(map).plan(points[i], points[i + 1]);
    ASSERT_EQ(route.found, fine.found) << route.reason;
    if (!route.found) continue;
    EXPECT_EQ(route.points.front(), points[i]);
    EXPECT_EQ(route.points.back(), points[i + 1]);
    for (std::size_t k = 1; k < route.points.size(); ++k)
      EXPECT_TRUE(planner.planner(map).line_of_sight(route.points[k - 1], route.points[k]));
    EXPECT_LE(route.length, fine.length * 1.02 + 0.1); // A* inside the road's clusters: as good as anywhere
  }
}

TEST(RoadMap, RunsOnThreadsShareOneRoadMapAndItsFieldsAndEstimateAlike) {
  const auto compiled = compile_world(bench::generated_warehouse());
  std::vector<Vec2> points;
  {
    GroundPlanner probe(compiled, GroundPlannerOptions{});
    points = free_points(probe.map(probe.map_for(0.25, 0.3, 0.0)).blocked, 16, 9);
  }
  std::vector<std::vector<double>> lengths(2);
  std::vector<std::size_t> built(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t)
    threads.emplace_back([&, t] {
      GroundPlanner planner(compiled, GroundPlannerOptions{});
      const auto map = planner.map_for(0.25, 0.3, 0.0);
      for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = 0; j < 4; ++j)
          lengths[t].push_back(planner.estimate(map, points[i], points[(i + 1 + 3 * j) % points.size()]).length);
      built[t] = planner.stats().fields_built;
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(lengths[0], lengths[1]);
  EXPECT_LE(built[0] + built[1], 4u * points.size()); // a goal's field is built once for both threads
}

} // namespace
} // namespace hemuro::physics
