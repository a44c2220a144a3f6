// Compiled worlds on disk: exact round trips, misses for anything stale or damaged.

#include "physics/compiled_world.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/occupancy_grid.hpp"
#include "physics/world.hpp"
#include "physics/world_cache.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"
#include "test/physics/test_worlds.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace hemuro::physics {
namespace {

using test::ScratchDir;
namespace fs = std::filesystem;

// A copy of the published-world fixture, so that tests may change its files.
fs::path copy_fixture(const ScratchDir& dir) {
  const fs::path from = test::fixtures_dir() / "worlds" / "published";
  fs::copy(from, dir.path() / "published", fs::copy_options::recursive);
  return dir.path() / "published" / "published.world";
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void expect_same_world(const StaticWorld& a, const StaticWorld& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source_file, b.source_file);
  EXPECT_EQ(a.warnings, b.warnings);
  EXPECT_EQ(a.input_files, b.input_files);
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_EQ(a.extent.min(), b.extent.min());
  EXPECT_EQ(a.extent.max(), b.extent.max());
  ASSERT_EQ(a.shapes.size(), b.shapes.size());
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    const Shape &s = a.shapes[i], &t = b.shapes[i];
    EXPECT_EQ(s.kind, t.kind);
    EXPECT_EQ(s.origin, t.origin);
    EXPECT_TRUE(s.pose.matrix() == t.pose.matrix()) << s.origin; // bit for bit
    EXPECT_EQ(s.size, t.size);
    EXPECT_EQ(s.plane_offset, t.plane_offset);
    ASSERT_EQ(bool(s.mesh), bool(t.mesh));
    if (s.mesh) {
      EXPECT_EQ(s.mesh->vertices, t.mesh->vertices);
      EXPECT_EQ(s.mesh->triangles, t.mesh->triangles);
    }
  }
}

TEST(WorldCache, FirstLoadCompilesTheSecondReadsTheEntryExactly) {
  ScratchDir dir;
  const fs::path world = copy_fixture(dir);
  const fs::path cache = dir.path() / "cache";
  const auto cold = load_compiled_world(world, {}, cache);
  EXPECT_FALSE(cold.from_cache);
  ASSERT_TRUE(fs::exists(cold.cache_file));
  // A map built by a run is stored with the world.
  const SlabSpec slab{0.05, 0.4, 0.05, 0.5};
  const auto map = cold.world->ground_map(slab, 0.3, 0.1);
  ASSERT_TRUE(store_compiled_world(*cold.world, cold.cache_file));

  const auto warm = load_compiled_world(world, {}, cache);
  ASSERT_TRUE(warm.from_cache);
  expect_same_world(cold.world->world(), warm.world->world());
  // Shared meshes stay shared: the two boxes use one mesh.
  const auto& shapes = warm.world->world().shapes;
  EXPECT_EQ(shapes[1].mesh.get(), shapes[2].mesh.get());
  const auto grids = warm.world->all_slab_grids();
  ASSERT_EQ(grids.size(), 1u);
  EXPECT_EQ(grids[0]->obstacles->cells(), cold.world->slab_grids(slab)->obstacles->cells());
  EXPECT_EQ(*grids[0]->distance, *cold.world->slab_grids(slab)->distance);
  ASSERT_EQ(warm.world->all_map_specs().size(), 1u);
  EXPECT_EQ(warm.world->ground_map(slab, 0.3, 0.1)->padded, map->padded);
  // No temporary file is left beside the entry.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(cache)) files += e.path().extension() == ".hcw" ? 1 : 100;
  EXPECT_EQ(files, 1u);
}

TEST(WorldCache, AChangedInputFileIsAMiss) {
  ScratchDir dir;
  const fs::path world = copy_fixture(dir);
  const fs::path cache = dir.path() / "cache";
  load_compiled_world(world, {}, cache);
  ASSERT_TRUE(load_compiled_world(world, {}, cache).from_cache);

  const fs::path waypoints = world.parent_path() / "published.waypoints.yaml";
  std::ofstream(waypoints, std::ios::app) << "  Added: [1.0, 1.0, 0.0]\n";
  const auto after_waypoints = load_compiled_world(world, {}, cache);
  EXPECT_FALSE(after_waypoints.from_cache);
  EXPECT_EQ(after_waypoints.world->world().waypoints.count("Added"), 1u);

  // A mesh changed in place, same size (100 -> 200): its content hash differs.
  const fs::path mesh = world.parent_path() / "models" / "whitespace_box" / "meshes" / "box.dae";
  std::string text = read(mesh);
  const auto at = text.find("-100 -50 -25 100");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "-100 -50 -25 200");
  std::ofstream(mesh, std::ios::binary) << text;
  EXPECT_FALSE(load_compiled_world(world, {}, cache).from_cache);
  EXPECT_TRUE(load_compiled_world(world, {}, cache).from_cache);
}

TEST(WorldCache, DamagedOrOtherVersionEntriesAreMissesNotErrors) {
  ScratchDir dir;
  const fs::path world = copy_fixture(dir);
  const fs::path cache = dir.path() / "cache";
  const auto cold = load_compiled_world(world, {}, cache);
  const std::string good = read(cold.cache_file);
  for (std::size_t cut : {std::size_t(0), std::size_t(5), good.size() / 2, good.size() - 1}) {
    std::ofstream(cold.cache_file, std::ios::binary) << good.substr(0, cut);
    EXPECT_EQ(decode_compiled_world(good.substr(0, cut)), nullptr) << cut;
    EXPECT_FALSE(load_compiled_world(world, {}, cache).from_cache) << cut;
  }
  std::string other = good;
  other[8] = char(kCompiledWorldFormat + 1); // the format version follows the 8-byte magic
  EXPECT_EQ(decode_compiled_world(other), nullptr);
  std::string flipped = good;
  for (std::size_t i = 16; i < flipped.size(); i += 97) flipped[i] = char(~flipped[i]);
  decode_compiled_world(flipped); // garbage inside: no crash, whatever it decodes to
}

TEST(WorldCache, TheKeyFollowsTheOptionsThatDecideWhatIsLoaded) {
  ScratchDir dir;
  const fs::path world = copy_fixture(dir);
  WorldLoadOptions a, b;
  b.model_paths.push_back(dir.path());
  EXPECT_NE(compiled_world_file(world, a, dir.path()), compiled_world_file(world, b, dir.path()));
  EXPECT_EQ(compiled_world_file(world, a, dir.path()), compiled_world_file(world, WorldLoadOptions{}, dir.path()));
}

TEST(CompiledWorld, BulletWorldsMadeFromItShareItsGridsAndScene) {
  const auto compiled = compile_world(load_world(test::fixtures_dir() / "worlds" / "published" / "published.world"));
  BodySpec body;
  body.radius = 0.3;
  auto first = make_bullet_world(compiled);
  const auto index = first->add_robot("r", body, Pose{Vec3(0, 3, 0), 0});
  EXPECT_TRUE(first->estimate_path(index, Vec3(0, 3, 0), Vec3(0, -4, 0), false).reachable);
  const auto maps = compiled->all_map_specs().size();
  EXPECT_EQ(maps, 1u);
  auto second = make_bullet_world(compiled);
  second->estimate_path(second->add_robot("r", body, Pose{Vec3(0, 3, 0), 0}), Vec3(0, 3, 0), Vec3(0, -4, 0), false);
  EXPECT_EQ(compiled->all_map_specs().size(), maps);
}

TEST(StartCheck, OutsideTheWorldOrInsideAnObstacleIsNamed) {
  const auto compiled = compile_world(load_world(test::fixtures_dir() / "worlds" / "published" / "published.world"));
  BodySpec body;
  body.radius = 0.3;
  EXPECT_EQ(start_problem(compiled, body, Pose{Vec3(0, 3, 0), 0}), "");
  EXPECT_THAT(start_problem(compiled, body, Pose{Vec3(50, 3, 0), 0}), ::testing::HasSubstr("outside the world"));
  const std::string inside = start_problem(compiled, body, Pose{Vec3(4, 0, 0), 0});
  EXPECT_THAT(inside, ::testing::HasSubstr("inside an obstacle: within the closed mesh of model 'box_a'"));
  const std::string overlapping = start_problem(compiled, body, Pose{Vec3(0, 5.8, 0), 0});
  EXPECT_THAT(overlapping, ::testing::HasSubstr("inside an obstacle: model 'fence' / link 'link' / collision 'north'"));
  body.drive = DriveKind::quadrotor;
  EXPECT_EQ(start_problem(compiled, body, Pose{Vec3(4, 0, 0), 0}), "") << "a quadrotor may start on top of things";
}

// A 6 x 4 m room whose walls are single-sided quads of one mesh, as published Gazebo worlds have them: no
// thickness, no inside (a ray from a free point crosses one quad of it, which a parity test reads as inside).
std::shared_ptr<const StaticWorld> room_of_quads() {
  auto mesh = std::make_shared<TriangleMesh>();
  const auto quad = [&](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
    const auto first = static_cast<std::uint32_t>(mesh->vertices.size());
    for (float z : {0.0f, 2.5f}) {
      mesh->vertices.emplace_back(a.x(), a.y(), z);
      mesh->vertices.emplace_back(b.x(), b.y(), z);
    }
    mesh->triangles.push_back({first, first + 1, first + 3});
    mesh->triangles.push_back({first, first + 3, first + 2});
  };
  quad({0, 0}, {6, 0});
  quad({6, 0}, {6, 4});
  quad({6, 4}, {0, 4});
  quad({0, 4}, {0, 0});
  auto world = std::make_shared<StaticWorld>();
  world->name = "room of quads";
  Shape floor;
  floor.kind = ShapeKind::plane;
  floor.size = Vec3::UnitZ();
  world->shapes.push_back(floor);
  Shape walls;
  walls.kind = ShapeKind::mesh;
  walls.mesh = mesh;
  walls.origin = "model 'room' / link 'link' / collision 'walls'";
  world->shapes.push_back(walls);
  world->extent = Eigen::AlignedBox3d(Vec3(0, 0, 0), Vec3(6, 4, 2.5));
  return world;
}

TEST(StartCheck, OpenMeshWallsAcceptAFreeStartAndRefuseAStartInTheWall) {
  const auto compiled = compile_world(room_of_quads());
  BodySpec body;
  body.radius = 0.25;
  for (const Vec3& free : {Vec3(1.5, 2, 0), Vec3(3, 1, 0), Vec3(5.6, 3.6, 0)})
    EXPECT_EQ(start_problem(compiled, body, Pose{free, 0}), "") << free.transpose();
  for (const Vec3& wall : {Vec3(3, 0.1, 0), Vec3(6, 2, 0), Vec3(0.2, 3, 0)}) {
    const std::string problem = start_problem(compiled, body, Pose{wall, 0});
    EXPECT_THAT(problem, ::testing::HasSubstr("inside an obstacle: model 'room' / link 'link' / collision 'walls' "
                                              "overlaps its footprint"))
      << wall.transpose();
  }
}

TEST(StartCheck, APolygonFootprintStartsWhereItFitsAtItsHeading) {
  // A 1.0 x 0.4 m box robot between two walls 0.8 m apart (y 0 and 0.8): lengthwise it fits, across it does not.
  const auto compiled = compile_world(test::WorldBuilder("gap").floor().wall_x(-5, 5, -0.05).wall_x(-5, 5, 0.85).build());
  BodySpec body;
  body.footprint = {{0.5, -0.2}, {0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}};
  body.radius = std::hypot(0.5, 0.2);
  EXPECT_EQ(start_problem(compiled, body, Pose{Vec3(0, 0.4, 0), 0.0}), "");
  EXPECT_THAT(start_problem(compiled, body, Pose{Vec3(0, 0.4, 0), 1.5707963}),
              ::testing::HasSubstr("inside an obstacle"));
}

} // namespace
} // namespace hemuro::physics
