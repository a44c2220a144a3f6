#include "physics/load_error.hpp"
#include "physics/waypoints_file.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::physics {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path fixture(const std::string& name) { return test::fixtures_dir() / "worlds" / name; }

LoadError load_error(const fs::path& file) {
  try {
    load_waypoints(file);
  } catch (const LoadError& e) {
    return e;
  }
  throw std::runtime_error("no LoadError for " + file.string());
}

TEST(WaypointsFile, ReadsNamedPositions) {
  const auto w = load_waypoints(fixture("frames.waypoints.yaml"));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(w.at("Dock").isApprox(Vec3(1.5, -2, 0)));
  EXPECT_EQ(default_waypoints_file("a/b/hospital.sdf"), fs::path("a/b/hospital.waypoints.yaml"));
}

TEST(WaypointsFile, EachBadEntryNamesFileAndEntry) {
  const auto two = load_error(fixture("bad_waypoints.yaml"));
  EXPECT_EQ(two.file(), fixture("bad_waypoints.yaml").string());
  EXPECT_EQ(two.element(), "waypoints/Gate");

  const auto word = load_error(fixture("bad_waypoints_value.yaml"));
  EXPECT_EQ(word.element(), "waypoints/Dock");
  EXPECT_THAT(word.message(), HasSubstr("coordinate y is not a number"));

  const auto syntax = load_error(fixture("bad_waypoints_syntax.yaml"));
  EXPECT_THAT(syntax.element(), HasSubstr("line "));
  EXPECT_THAT(syntax.message(), HasSubstr("not valid YAML"));

  const auto root = load_error(fixture("bad_waypoints_root.yaml"));
  EXPECT_EQ(root.element(), "waypoints");

  const auto missing = load_error(fixture("none.yaml"));
  EXPECT_THAT(missing.message(), HasSubstr("does not exist"));
}

TEST(WaypointsFile, DuplicateAndNonFiniteEntries) {
  test::ScratchDir dir;
  const auto dup = load_error(dir.write("dup.yaml", "waypoints:\n  A: [0, 0, 0]\n  A: [1, 1, 1]\n"));
  EXPECT_EQ(dup.element(), "waypoints/A");
  EXPECT_THAT(dup.message(), HasSubstr("duplicate"));
  const auto inf = load_error(dir.write("inf.yaml", "waypoints:\n  B: [0, .inf, 0]\n"));
  EXPECT_EQ(inf.element(), "waypoints/B");
  EXPECT_THAT(inf.message(), HasSubstr("not finite"));
}

} // namespace
} // namespace hemuro::physics
