#include "physics/inspect.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::physics {
namespace {

using ::testing::HasSubstr;

TEST(Inspect, RobotSummaryNamesLinksJointsMassExtentAndWarnings) {
  const auto robot = load_urdf(test::fixtures_dir() / "urdf" / "warnings_and_poses.urdf",
                               {test::fixtures_dir() / "urdf" / "packages"});
  const std::string text = describe(*robot);
  EXPECT_THAT(text, HasSubstr("robot 'fixture_robot'"));
  EXPECT_THAT(text, HasSubstr("root link: zeta_base"));
  EXPECT_THAT(text, HasSubstr("links (5):"));
  EXPECT_THAT(text, HasSubstr("  alpha_arm: mass 0.0001 kg, 1 collision shape\n"));
  EXPECT_THAT(text, HasSubstr("    sphere r 0.050 m at (1.000, 1.000, 0.000)"));
  EXPECT_THAT(text, HasSubstr("mesh 4 triangles"));
  EXPECT_THAT(text, HasSubstr("joints (4):"));
  EXPECT_THAT(text, HasSubstr("  arm_joint: revolute, zeta_base -> alpha_arm\n"));
  EXPECT_THAT(text, HasSubstr("tree:\n  zeta_base\n"));
  EXPECT_THAT(text, HasSubstr("    alpha_arm [revolute arm_joint]\n"));
  EXPECT_THAT(text, HasSubstr("total mass: 3.5 kg"));
  EXPECT_THAT(text, HasSubstr("collision shapes: 4, triangles: 4"));
  EXPECT_THAT(text, HasSubstr("x -0.200..1.050, y -0.100..1.050, z -0.050..0.800 m"));
  EXPECT_THAT(text, HasSubstr("footprint radius: 1.464 m"));
  EXPECT_THAT(text, HasSubstr("warnings (5):\n  - link 'alpha_arm': implausible inertial"));
}

TEST(Inspect, WorldSummaryNamesShapesTrianglesExtentPositionsAndWarnings) {
  const auto world = load_world(test::fixtures_dir() / "worlds" / "frames.sdf");
  const std::string text = describe(*world);
  EXPECT_THAT(text, HasSubstr("world 'frames' ("));
  EXPECT_THAT(text, HasSubstr("shapes: 8 (box 1, cylinder 1, mesh 4, plane 1, sphere 1)"));
  EXPECT_THAT(text, HasSubstr("  model 'turned' / link 'a' / collision 'ball': sphere r 0.250 m at (10.000, 2.000, 0.000)"));
  EXPECT_THAT(text, HasSubstr("  model 'ground' / link 'link' / collision 'plane': plane normal (0.000, 0.000, 1.000)"));
  EXPECT_THAT(text, HasSubstr("triangles: 16\n"));
  EXPECT_THAT(text, HasSubstr("extent: x 0.000..10.250, y -10.000..2.600, z -0.250..9.000 m"));
  EXPECT_THAT(text, HasSubstr("named positions (2):\n  Dock: (1.500, -2.000, 0.000)\n  Roof: (0.000, 0.000, 3.250)\n"));
  EXPECT_THAT(text, HasSubstr("warnings (0): none"));
}

TEST(Inspect, EmptyWorld) {
  const std::string text = describe(*make_empty_world({{"Home", Vec3(1, 0, 0)}}));
  EXPECT_THAT(text, HasSubstr("world 'empty' (built in)"));
  EXPECT_THAT(text, HasSubstr("extent: empty"));
  EXPECT_THAT(text, HasSubstr("Home: (1.000, 0.000, 0.000)"));
}

} // namespace
} // namespace hemuro::physics
