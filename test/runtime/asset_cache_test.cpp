// The batch's asset cache: each file loaded once, shared, errors kept.

#include "physics/load_error.hpp"
#include "runtime/asset_cache.hpp"
#include "runtime/parallel.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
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

TEST(AssetCache, AWorldFromTheCompiledCacheSaysItsWarningsAgain) {
  const auto cache_dir = std::filesystem::temp_directory_path() / ("hemuro_cache_" + std::to_string(std::random_device{}()));
  const char* before = std::getenv("HEMURO_CACHE_DIR");
  const std::string kept = before ? before : "";
  setenv("HEMURO_CACHE_DIR", cache_dir.c_str(), 1);
  std::ostringstream logged;
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(logged)));
  bool first_from_cache = true, second_from_cache = false;
  std::string first_log;
  {
    runtime::AssetCache cache;
    first_from_cache = cache.world(world_spec("static_inertia.sdf")).from_cache;
    first_log = logged.str();
    logged.str("");
  }
  {
    runtime::AssetCache cache;
    second_from_cache = cache.world(world_spec("static_inertia.sdf")).from_cache;
  }
  spdlog::set_default_logger(previous);
  if (before) setenv("HEMURO_CACHE_DIR", kept.c_str(), 1);
  else unsetenv("HEMURO_CACHE_DIR");
  std::error_code ec;
  std::filesystem::remove_all(cache_dir, ec);
  EXPECT_FALSE(first_from_cache);
  EXPECT_NE(first_log.find("model 'pushcart' is not static"), std::string::npos) << first_log;
  EXPECT_TRUE(second_from_cache);
  EXPECT_NE(logged.str().find("static_inertia.sdf: model 'pushcart' is not static"), std::string::npos)
    << "the compiled world keeps its warnings and the cached load says them: " << logged.str();
}
