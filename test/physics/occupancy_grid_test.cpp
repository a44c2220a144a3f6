#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/occupancy_grid.hpp"
#include "test/physics/test_worlds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hemuro::physics {
namespace {

using test::WorldBuilder;

SlabRaster slab(double z_min = 0.05, double z_max = 0.3, double padding = 0.0) {
  SlabRaster s;
  s.z_min = z_min;
  s.z_max = z_max;
  s.resolution = 0.05;
  s.padding = padding;
  return s;
}

TEST(OccupancyGrid, BoxRasterisesToItsCells) {
  // Bounds from the two boxes: (0, 0) .. (4, 3); the test box spans cells x 20..39, y 20..29.
  auto world = WorldBuilder()
                 .floor()
                 .box(Vec3(0, 0, 0), Vec3(0.05, 0.05, 1), "corner")
                 .box(Vec3(1.0, 1.0, 0), Vec3(2.0, 1.5, 1), "box")
                 .box(Vec3(3.95, 2.95, 0), Vec3(4, 3, 1), "corner")
                 .build();
  const OccupancyGrid grid = rasterise_slab(*world, slab());
  ASSERT_EQ(grid.width(), 80);
  ASSERT_EQ(grid.height(), 60);
  EXPECT_EQ(grid.occupied_count(), 20u * 10u + 2u);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const bool in_box = x >= 20 && x < 40 && y >= 20 && y < 30;
      const bool corner = (x == 0 && y == 0) || (x == 79 && y == 59);
      ASSERT_EQ(grid.occupied(Cell(x, y)), in_box || corner) << x << ", " << y;
    }
}

TEST(OccupancyGrid, SlabIgnoresGeometryBelowAndAbove) {
  auto world = WorldBuilder()
                 .floor()
                 .box(Vec3(0, 0, 0), Vec3(1, 1, 0.02), "ground paint")
                 .box(Vec3(2, 0, 0.5), Vec3(3, 1, 0.6), "table top over the robot")
                 .box(Vec3(4, 0, 0.0), Vec3(5, 1, 0.1), "low step")
                 .build();
  const OccupancyGrid grid = rasterise_slab(*world, slab());
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(0.5, 0.5))));
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(2.5, 0.5))));
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(4.5, 0.5))));
  EXPECT_EQ(grid.occupied_count(), 20u * 20u);
}

TEST(OccupancyGrid, RotatedBoxAndCylinderAreFilledSolid) {
  StaticWorld world;
  Shape box;
  box.kind = ShapeKind::box;
  box.size = Vec3(2.0, 0.2, 1.0);
  box.pose = Eigen::Translation3d(0, 0, 0.5) * Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ());
  world.shapes.push_back(box);
  Shape cylinder;
  cylinder.kind = ShapeKind::cylinder;
  cylinder.size = Vec3(0.5, 0.5, 1.0);
  cylinder.pose = Eigen::Isometry3d(Eigen::Translation3d(3, 0, 0.5));
  world.shapes.push_back(cylinder);
  const OccupancyGrid grid = rasterise_slab(world, slab(0.05, 0.3, 0.5));
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(0.5, 0.5))));
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(-0.6, -0.6))));
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(0.5, -0.5))));
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(3.0, 0.0))));   // the inside of the cylinder
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(3.45, 0.0))));
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(3.6, 0.0))));
  // Area of the cylinder's disc (0.785 m^2) within the conservative cell overshoot.
  std::size_t disc = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.occupied(Cell(x, y)) && grid.centre(Cell(x, y)).x() > 2.0) ++disc;
  const double area = disc * 0.05 * 0.05;
  EXPECT_GT(area, std::numbers::pi * 0.25);
  EXPECT_LT(area, std::numbers::pi * 0.55 * 0.55);
}

TEST(OccupancyGrid, MeshTrianglesCrossingTheSlabAreMarked) {
  // A vertical mesh wall from (0, 0) to (2, 0), 1 m high, and a horizontal
  // triangle inside the slab (a low shelf board).
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {2, 0, 0}, {2, 0, 1}, {0, 0, 1}, {0, 1, 0.2}, {1, 1, 0.2}, {0, 2, 0.2}};
  mesh->triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
  StaticWorld world;
  Shape shape;
  shape.kind = ShapeKind::mesh;
  shape.mesh = mesh;
  world.shapes.push_back(shape);
  const OccupancyGrid grid = rasterise_slab(world, slab(0.05, 0.3, 0.5));
  for (double x = 0.025; x < 2.0; x += 0.05) EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(x, 0.01))));
  EXPECT_TRUE(grid.occupied(grid.cell_of(Vec2(0.2, 1.2))));
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(1.0, 0.5))));
  EXPECT_FALSE(grid.occupied(grid.cell_of(Vec2(0.9, 1.9))));
}

TEST(OccupancyGrid, DistanceTransformIsEuclidean) {
  OccupancyGrid grid(Vec2::Zero(), 0.1, 50, 50);
  grid.set(Cell(10, 10), true);
  const std::vector<float> distance = obstacle_distance(grid);
  EXPECT_FLOAT_EQ(distance[grid.index(Cell(10, 10))], 0.0f);
  EXPECT_NEAR(distance[grid.index(Cell(13, 14))], 0.5, 1e-6);
  EXPECT_NEAR(distance[grid.index(Cell(40, 10))], 3.0, 1e-6);
  EXPECT_NEAR(distance[grid.index(Cell(20, 20))], std::sqrt(2.0), 1e-6);
}

TEST(OccupancyGrid, InflationGrowsObstaclesByTheRadius) {
  OccupancyGrid grid(Vec2::Zero(), 0.05, 100, 100);
  grid.set(Cell(50, 50), true);
  const std::vector<float> distance = obstacle_distance(grid);
  const OccupancyGrid inflated = inflate(grid, distance, 0.30);
  // Cells whose centres are closer than 0.30 m (6 cells) to (50, 50): a disc of radius 6 cells, exclusive.
  std::size_t expected = 0;
  for (int dy = -7; dy <= 7; ++dy)
    for (int dx = -7; dx <= 7; ++dx)
      if (dx * dx + dy * dy < 36) ++expected;
  EXPECT_EQ(inflated.occupied_count(), expected);
  EXPECT_TRUE(inflated.occupied(Cell(55, 50)));
  EXPECT_FALSE(inflated.occupied(Cell(56, 50)));
  EXPECT_TRUE(inflated.occupied(Cell(54, 54)));
  EXPECT_FALSE(inflated.occupied(Cell(55, 55)));
}

} // namespace
} // namespace hemuro::physics
