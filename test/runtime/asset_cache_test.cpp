// The batch's asset cache: each file loaded once, shared, errors kept.

#include "physics/load_error.hpp"
#include "runtime/asset_cache.hpp"
#include "runtime/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

using namespace hemuro;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

config::WorldSpec world_spec(const std::string& file) {
  config::WorldSpec w;
  w.kind = "sdf";
  w.file = source + "/test/physics/fixtures/worlds/" + file;
  return w;
}

} // namespace

TEST(AssetCache, EachWorldAndUrdfIsLoadedOnceForEveryThreadAndShared) {
  runtime::AssetCache cache;
  std::vector<std::shared_ptr<const physics::CompiledWorld>> worlds(8);
  std::vector<std::shared_ptr<const physics::RobotGeometry>> bodies(8);
  runtime::for_each_parallel(8, 4, [&](std::size_t i) {
    worlds[i] = cache.world(world_spec("frames.sdf")).world;
    bodies[i] = cache.urdf(source + "/models/urdf/rosbot2.urdf");
  });
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_NE(worlds[i], nullptr);
    EXPECT_EQ(worlds[i], worlds[0]) << "the same object, not a copy";
    EXPECT_EQ(bodies[i], bodies[0]);
  }
  EXPECT_FALSE(worlds[0]->world().waypoints.empty()) << "with its waypoints file";
  EXPECT_EQ(cache.world_loads(), 1u);
  EXPECT_EQ(cache.urdf_loads(), 1u);
  cache.urdf(source + "/models/urdf/p3dx.urdf");
  EXPECT_EQ(cache.urdf_loads(), 2u);
}

TEST(AssetCache, AFailedLoadFailsEveryAskerWithItsError) {
  runtime::AssetCache cache;
  std::atomic<int> failures{0};
  runtime::for_each_parallel(4, 2, [&](std::size_t) {
    try {
      cache.world(world_spec("malformed.sdf"));
    } catch (const physics::LoadError& e) {
      if (std::string{e.what()}.find("malformed.sdf") != std::string::npos) ++failures;
    }
  });
  EXPECT_EQ(failures.load(), 4);
}
