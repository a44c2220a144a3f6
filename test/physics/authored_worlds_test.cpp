// The project's own worlds (tools/worldgen/worldgen.py): counts, extents,
// named positions, clearance and reachability on the loaded meshes.

#include "physics/mesh_loader.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"
#include "floor_raster.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <map>

namespace hemuro::physics {
namespace {

using test::Vec2;

constexpr double robot_radius = 0.3;  // [m]
constexpr double min_clearance = 0.5; // [m] from any geometry below 2 m
constexpr double ground_slice = 0.4;  // [m] heights a ground robot sweeps

std::map<std::string, Vec3> hospital_waypoints() {
  return {{"Reception", {0, 2, 0}},   {"Room01", {10.5, 5.5, 0}},  {"Room02", {10.5, 10.5, 0}},
          {"Room03", {-10.5, 5.5, 0}}, {"Room04", {-10.5, 10.5, 0}}, {"BigRoom01", {3, 12, 0}},
          {"BigRoom02", {0, 14, 0}},  {"BigRoom03", {-3, 12, 0}},  {"Storage01", {8, 14, 0}},
          {"Storage02", {-8, 14, 0}}, {"Stairs01", {5, 18, 0}},    {"Stairs02", {-5, 18, 0}},
          {"CStation1", {9, 14, 0}},  {"CStation2", {-9, 14, 0}}};
}

std::map<std::string, Vec3> warehouse_waypoints() {
  return {{"CStation1", {4.5, -9, 0}},   {"UAVBase", {5.5, -9, 0}},  {"Corridor01", {4.5, -5.8, 0}},
          {"Corridor02", {4.5, -3.8, 0}}, {"Corridor03", {4.5, -1.8, 0}}, {"Area01", {-1, -7, 0}},
          {"Area02", {-1, -4, 0}},        {"Area03", {-1, -1, 0}},    {"Area04", {-1, 2, 0}},
          {"Area05", {-1, 5, 0}}};
}

// Waypoints, robot starts and the charging spots P, P + (1, 0, 0), P - (1, 0, 0) of each station.
std::map<std::string, Vec2> points_to_check(const StaticWorld& world, const std::map<std::string, Vec2>& starts) {
  std::map<std::string, Vec2> points = starts;
  for (const auto& [name, p] : world.waypoints) {
    points[name] = p.head<2>();
    if (name.starts_with("CStation")) {
      points[name + " spot 2"] = p.head<2>() + Vec2(1, 0);
      points[name + " spot 3"] = p.head<2>() - Vec2(1, 0);
    }
  }
  return points;
}

void expect_clear_and_connected(const StaticWorld& world, const std::map<std::string, Vec2>& points) {
  const auto low = test::floor_projections(world, 0.0, 2.0);
  for (const auto& [name, p] : points)
    EXPECT_GE(test::clearance(low, p), min_clearance - 1e-9) << name << " at " << p.transpose();

  const auto slice = test::floor_projections(world, 0.0, ground_slice);
  Eigen::AlignedBox2d area(world.extent.min().head<2>(), world.extent.max().head<2>());
  const test::FloorRaster raster(slice, area, 0.05, robot_radius);
  const auto& [first_name, first] = *points.begin();
  const auto reached = raster.reachable_from(first);
  for (const auto& [name, p] : points)
    EXPECT_TRUE(reached[raster.at(p)]) << name << " is not reachable from " << first_name << " for radius "
                                       << robot_radius;
}

// Loaded once for the tests that only read them (sdformat takes about a second per world).
const StaticWorld& hospital() {
  static const auto world = load_world(test::worlds_dir() / "hospital" / "hospital.sdf");
  return *world;
}

const StaticWorld& warehouse() {
  static const auto world = load_world(test::worlds_dir() / "warehouse" / "warehouse.sdf");
  return *world;
}

void expect_extent(const StaticWorld& world, const Vec3& min, const Vec3& max) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(world.extent.min()[i], min[i], 0.01) << "axis " << i;
    EXPECT_NEAR(world.extent.max()[i], max[i], 0.01) << "axis " << i;
  }
}

// Two rooms of 4 x 4 m side by side; the wall between them has a door gap of `door` metres.
std::shared_ptr<const StaticWorld> two_rooms(double door) {
  auto mesh = std::make_shared<TriangleMesh>();
  auto add_box = [&](const Vec3& lo, const Vec3& hi) {
    const auto first = static_cast<std::uint32_t>(mesh->vertices.size());
    for (int i = 0; i < 8; ++i)
      mesh->vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    for (const auto& t : {std::array{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}})
      mesh->triangles.push_back({first + t[0], first + t[1], first + t[2]});
  };
  add_box({-4.1, -2.1, 0}, {4.1, -1.9, 3});
  add_box({-4.1, 1.9, 0}, {4.1, 2.1, 3});
  add_box({-4.1, -2, 0}, {-3.9, 2, 3});
  add_box({3.9, -2, 0}, {4.1, 2, 3});
  add_box({-0.1, -2, 0}, {0.1, -door / 2, 3});
  add_box({-0.1, door / 2, 0}, {0.1, 2, 3});
  add_box({-0.1, -door / 2, 2.1}, {0.1, door / 2, 3}); // lintel: above the robots' slice
  auto world = std::make_shared<StaticWorld>();
  Shape shape;
  shape.kind = ShapeKind::mesh;
  shape.mesh = mesh;
  world->shapes.push_back(shape);
  world->extent = Eigen::AlignedBox3d(Vec3(-4.1, -2.1, 0), Vec3(4.1, 2.1, 3));
  world->waypoints = {{"West", Vec3(-2, 0, 0)}, {"East", Vec3(2, 0, 0)}};
  return world;
}

TEST(FloorRaster, ADoorOfOneMetreLetsARobotThroughAndAnarrowOneDoesNot) {
  for (const auto& [door, passable] : {std::pair{1.0, true}, std::pair{0.5, false}}) {
    const auto world = two_rooms(door);
    const auto slice = test::floor_projections(*world, 0.0, ground_slice);
    Eigen::AlignedBox2d area(world->extent.min().head<2>(), world->extent.max().head<2>());
    const test::FloorRaster raster(slice, area, 0.05, robot_radius);
    const auto reached = raster.reachable_from(Vec2(-2, 0));
    EXPECT_TRUE(reached[raster.at(Vec2(-2, 1))]) << door;
    EXPECT_EQ(reached[raster.at(Vec2(2, 0))], passable) << door;
    EXPECT_NEAR(test::clearance(slice, Vec2(-2, 0)), 1.9, 1e-6);
    EXPECT_NEAR(test::clearance(slice, Vec2(0, 0)), door / 2, 1e-6);
  }
}

TEST(AuthoredWorlds, HospitalLoadsWithItsCountsExtentAndWaypoints) {
  auto meshes = std::make_shared<MeshLoader>();
  const auto t0 = std::chrono::steady_clock::now();
  const auto world = load_world(test::worlds_dir() / "hospital" / "hospital.sdf", {{}, {}, meshes});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("load_ms", std::to_string(ms));
  std::cout << "hospital loaded in " << ms << " ms\n";

  EXPECT_EQ(world->name, "hospital");
  EXPECT_EQ(world->shapes.size(), 27u); // 26 model instances + the floor plane
  EXPECT_EQ(world->triangle_count(), 1968u);
  EXPECT_EQ(meshes->files_read(), 7u); // one per model, however often it is placed
  expect_extent(*world, Vec3(-12.6, -5.0, 0.0), Vec3(12.6, 21.0, 3.0));
  EXPECT_EQ(world->waypoints.size(), hospital_waypoints().size());
  for (const auto& [name, p] : hospital_waypoints()) {
    ASSERT_TRUE(world->waypoints.contains(name)) << name;
    EXPECT_TRUE(world->waypoints.at(name).isApprox(p)) << name;
  }
  EXPECT_TRUE(world->warnings.empty()) << world->warnings.front();
  std::size_t planes = 0;
  for (const auto& s : world->shapes) planes += s.kind == ShapeKind::plane;
  EXPECT_EQ(planes, 1u);
}

TEST(AuthoredWorlds, HospitalPositionsAreClearAndReachable) {
  const StaticWorld* world = &hospital();
  const std::map<std::string, Vec2> starts{{"start Thor", {4, 7}}, {"start Afrodite", {-2, 7}},
                                           {"start Zeus", {-4, 7}}, {"start Athena", {2, 7}}};
  const auto points = points_to_check(*world, starts);
  EXPECT_EQ(points.size(), 14u + 4u + 4u);
  expect_clear_and_connected(*world, points);
}

TEST(AuthoredWorlds, HospitalDoorsAreAtLeastOneMetreWide) {
  const StaticWorld* world = &hospital();
  const auto slice = test::floor_projections(*world, 0.0, ground_slice);
  // the middle of the Room01 door in the x = 7.2 wall, and of the BigRoom02 door in the y = 9 wall
  EXPECT_GE(test::clearance(slice, Vec2(7.2, 5.5)), 0.5);
  EXPECT_GE(test::clearance(slice, Vec2(0.0, 9.0)), 0.5);
  // and the walls beside them are there
  EXPECT_EQ(test::clearance(slice, Vec2(7.2, 7.0)), 0.0);
  EXPECT_EQ(test::clearance(slice, Vec2(1.0, 9.0)), 0.0);
}

TEST(AuthoredWorlds, WarehouseLoadsWithItsCountsExtentAndWaypoints) {
  auto meshes = std::make_shared<MeshLoader>();
  const auto t0 = std::chrono::steady_clock::now();
  const auto world = load_world(test::worlds_dir() / "warehouse" / "warehouse.sdf", {{}, {}, meshes});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("load_ms", std::to_string(ms));
  std::cout << "warehouse loaded in " << ms << " ms\n";

  EXPECT_EQ(world->name, "warehouse");
  EXPECT_EQ(world->shapes.size(), 21u); // 20 model instances + the floor plane
  EXPECT_EQ(world->triangle_count(), 1200u);
  EXPECT_EQ(meshes->files_read(), 8u);
  // the walls are a Collada file in centimetres: 14 x 21 x 9 m
  expect_extent(*world, Vec3(-7.0, -10.5, 0.0), Vec3(7.0, 10.5, 9.0));
  EXPECT_EQ(world->waypoints.size(), warehouse_waypoints().size());
  for (const auto& [name, p] : warehouse_waypoints()) {
    ASSERT_TRUE(world->waypoints.contains(name)) << name;
    EXPECT_TRUE(world->waypoints.at(name).isApprox(p)) << name;
  }
  EXPECT_TRUE(world->warnings.empty()) << world->warnings.front();
}

TEST(AuthoredWorlds, WarehousePositionsAreClearAndReachable) {
  const StaticWorld* world = &warehouse();
  const auto points = points_to_check(*world, {});
  EXPECT_EQ(points.size(), 10u + 2u);
  expect_clear_and_connected(*world, points);
}

TEST(AuthoredWorlds, WarehouseShelvesHaveRealHeightsAndTheUavCanCrossTheLowOne) {
  const StaticWorld* world = &warehouse();
  std::map<std::string, double> tops;
  for (const auto& s : world->shapes)
    if (s.kind == ShapeKind::mesh) {
      double top = 0;
      for (const auto& v : s.mesh->vertices) top = std::max(top, (s.pose * v.cast<double>()).z());
      tops[s.origin.substr(0, s.origin.find(" / "))] = top;
    }
  EXPECT_NEAR(tops.at("model 'shelf_tall_01'"), 2.6, 1e-6);
  EXPECT_NEAR(tops.at("model 'rack_west'"), 4.0, 1e-6);
  EXPECT_NEAR(tops.at("model 'shelf_low_01'"), 1.2, 1e-6);

  // Straight from the UAV base to Area03 at 1.5 m: over the low shelf, clear of everything else.
  const Vec2 base = world->waypoints.at("UAVBase").head<2>(), area = world->waypoints.at("Area03").head<2>();
  double highest = 0, over_shelf = 0;
  for (int k = 0; k <= 1000; ++k) {
    const Vec2 p = base + (area - base) * (k / 1000.0);
    const double top = test::top_at(*world, p);
    highest = std::max(highest, top);
    if (top > 1.0) over_shelf += (area - base).norm() / 1000.0;
  }
  EXPECT_NEAR(highest, 1.2, 1e-6);
  EXPECT_GT(over_shelf, 0.8); // metres of the path above the shelf
}

} // namespace
} // namespace hemuro::physics
