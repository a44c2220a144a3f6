// The AWS RoboMaker small warehouse, read in place from ../shared/realdata
// (third-party, never part of the repository; skipped where it is absent).

#include "physics/inspect.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

namespace hemuro::physics {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path warehouse() { return test::realdata_dir() / "small_warehouse"; }

TEST(AwsWarehouse, LoadsInMetresWithToleratedInertiaWarnings) {
  HEMURO_REQUIRE_REALDATA("small_warehouse");
  auto meshes = std::make_shared<MeshLoader>();
  const auto t0 = std::chrono::steady_clock::now();
  const auto world = load_world(warehouse() / "worlds" / "no_roof_small_warehouse.world",
                                {{warehouse() / "models"}, {}, meshes});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("load_ms", std::to_string(ms));
  std::cout << "AWS small warehouse loaded in " << ms << " ms, " << world->triangle_count() << " triangles\n";

  EXPECT_EQ(world->name, "default");
  EXPECT_EQ(world->shapes.size(), 25u); // one mesh collision per included model
  EXPECT_EQ(meshes->files_read(), 12u); // 25 includes of 12 distinct models
  EXPECT_EQ(world->triangle_count(), 1600u);
  // 14 x 21 m of walls, in metres (the Collada files are in centimetres)
  EXPECT_NEAR(world->extent.sizes().x(), 13.98, 0.05);
  EXPECT_NEAR(world->extent.sizes().y(), 20.91, 0.05);
  EXPECT_NEAR(world->extent.min().x(), -6.99, 0.05);
  EXPECT_NEAR(world->extent.max().y(), 10.45, 0.05);
  EXPECT_LT(world->extent.max().z(), 12.0);
  EXPECT_GT(world->extent.max().z(), 8.0);

  // GroundB's invalid inertia is a warning, not an error
  ASSERT_FALSE(world->warnings.empty());
  EXPECT_THAT(world->warnings.front(), HasSubstr("aws_robomaker_warehouse_GroundB_01"));
  EXPECT_THAT(world->warnings.front(), HasSubstr("invalid inertia"));

  // a nested include keeps its wrapper's pose: ShelfE_01_003 at (4.73156, -8.6651)
  bool found = false;
  for (const auto& s : world->shapes)
    if (s.origin.starts_with("model 'aws_robomaker_warehouse_ShelfE_01_003::")) {
      found = true;
      EXPECT_NEAR(s.pose.translation().x(), 4.73156, 1e-6);
      EXPECT_NEAR(s.pose.translation().y(), -8.6651, 1e-6);
    }
  EXPECT_TRUE(found);
  EXPECT_THAT(describe(*world), HasSubstr("invalid inertia"));
}

TEST(AwsWarehouse, WithoutItsModelPathTheIncludesAreFoundBesideTheWorldsFolder) {
  HEMURO_REQUIRE_REALDATA("small_warehouse");
  // <world dir>/../models is searched by default
  const auto world = load_world(warehouse() / "worlds" / "no_roof_small_warehouse.world");
  EXPECT_EQ(world->shapes.size(), 25u);
}

TEST(AwsWarehouse, AnUnknownModelPathGivesTheIncludeThatFailed) {
  HEMURO_REQUIRE_REALDATA("small_warehouse");
  test::ScratchDir dir;
  const auto copy = dir.write("worlds/small.world", R"(<?xml version="1.0"?>
<sdf version="1.6">
  <world name="default">
    <model name="aws_robomaker_warehouse_ShelfF_01_001">
      <include>
        <uri>model://aws_robomaker_warehouse_ShelfF_01</uri>
      </include>
      <pose frame="">-5.795143 -0.956635 0 0 0 0</pose>
    </model>
  </world>
</sdf>
)");
  try {
    load_world(copy, {{dir.path() / "empty_models"}, {}, nullptr});
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), copy.string());
    EXPECT_THAT(e.element(), HasSubstr("include"));
    EXPECT_THAT(e.message(), HasSubstr("unknown model 'aws_robomaker_warehouse_ShelfF_01'"));
  }
}

} // namespace
} // namespace hemuro::physics
