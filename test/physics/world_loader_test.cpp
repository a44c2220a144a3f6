#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

namespace hemuro::physics {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path fixture(const std::string& name) { return test::fixtures_dir() / "worlds" / name; }
fs::path fixture_models() { return test::fixtures_dir() / "worlds" / "models"; }

const Shape& shape(const StaticWorld& world, const std::string& origin) {
  auto it = std::find_if(world.shapes.begin(), world.shapes.end(), [&](const Shape& s) { return s.origin == origin; });
  if (it == world.shapes.end()) throw std::runtime_error("no shape " + origin);
  return *it;
}

double yaw(const Eigen::Isometry3d& pose) {
  const Vec3 x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

LoadError load_error(const fs::path& file, WorldLoadOptions options = {}) {
  try {
    load_world(file, options);
  } catch (const LoadError& e) {
    return e;
  }
  throw std::runtime_error("no LoadError for " + file.string());
}

TEST(WorldLoader, NestedModelsInSdf16ComposeModelLinkAndCollisionPoses) {
  const auto world = load_world(fixture("nested_poses.world"), {{fixture_models()}, {}, nullptr});
  EXPECT_EQ(world->name, "nested");
  ASSERT_EQ(world->shapes.size(), 1u);
  const Shape& box = shape(*world, "model 'outer::fixture_box' / link 'link' / collision 'box'");
  EXPECT_EQ(box.kind, ShapeKind::box);
  EXPECT_TRUE(box.size.isApprox(Vec3(2, 1, 0.5)));
  EXPECT_TRUE(box.pose.translation().isApprox(Vec3(1, 3, 1), 1e-9)) << box.pose.translation().transpose();
  EXPECT_NEAR(yaw(box.pose), std::numbers::pi / 2, 1e-9);
  EXPECT_TRUE(world->extent.min().isApprox(Vec3(0.5, 2, 0.75), 1e-9)) << world->extent.min().transpose();
  EXPECT_TRUE(world->extent.max().isApprox(Vec3(1.5, 4, 1.25), 1e-9)) << world->extent.max().transpose();
  EXPECT_TRUE(world->waypoints.empty());
}

TEST(WorldLoader, RelativeToFramesPrimitivesPlanesAndMeshesInSdf17) {
  auto meshes = std::make_shared<MeshLoader>();
  // fixture models are found through the default <world dir>/models
  const auto world = load_world(fixture("frames.sdf"), {{}, {}, meshes});
  EXPECT_EQ(world->name, "frames");
  EXPECT_EQ(world->shapes.size(), 8u);

  const Shape& plane = shape(*world, "model 'ground' / link 'link' / collision 'plane'");
  EXPECT_EQ(plane.kind, ShapeKind::plane);
  EXPECT_TRUE(plane.size.isApprox(Vec3::UnitZ()));
  EXPECT_NEAR(plane.plane_offset, 0.0, 1e-12);

  const Shape& ball = shape(*world, "model 'turned' / link 'a' / collision 'ball'");
  EXPECT_EQ(ball.kind, ShapeKind::sphere);
  EXPECT_NEAR(ball.size.x(), 0.25, 1e-12);
  EXPECT_TRUE(ball.pose.translation().isApprox(Vec3(10, 2, 0), 1e-9)) << ball.pose.translation().transpose();

  const Shape& post = shape(*world, "model 'turned' / link 'b' / collision 'post'");
  EXPECT_EQ(post.kind, ShapeKind::cylinder);
  EXPECT_TRUE(post.size.isApprox(Vec3(0.1, 0.1, 1)));
  EXPECT_TRUE(post.pose.translation().isApprox(Vec3(9, 2, 0.5), 1e-9)) << post.pose.translation().transpose();

  const Shape& on_frame = shape(*world, "model 'turned' / link 'b' / collision 'on_frame'");
  EXPECT_TRUE(on_frame.pose.translation().isApprox(Vec3(10, 2.5, 1), 1e-9)) << on_frame.pose.translation().transpose();

  const Shape& tetra = shape(*world, "model 'mesh_b' / link 'link' / collision 'tetra'");
  ASSERT_EQ(tetra.kind, ShapeKind::mesh);
  Eigen::AlignedBox3d box;
  for (const auto& v : tetra.mesh->vertices) box.extend(tetra.pose * v.cast<double>());
  EXPECT_TRUE(box.min().isApprox(Vec3(0, -10, 0), 1e-6)) << box.min().transpose();
  EXPECT_TRUE(box.max().isApprox(Vec3(2, -7, 4), 1e-6)) << box.max().transpose();

  EXPECT_EQ(world->triangle_count(), 16u);
  EXPECT_EQ(meshes->files_read(), 1u); // one file for four mesh collisions
  EXPECT_EQ(meshes->cache_hits(), 3u);
  EXPECT_TRUE(world->extent.min().isApprox(Vec3(0, -10, -0.25), 1e-9)) << world->extent.min().transpose();
  EXPECT_TRUE(world->extent.max().isApprox(Vec3(10.25, 2.6, 9), 1e-9)) << world->extent.max().transpose();
  EXPECT_TRUE(world->warnings.empty()) << world->warnings.front();
}

TEST(WorldLoader, WaypointsBesideTheWorldOrGivenInTheOptions) {
  const auto beside = load_world(fixture("frames.sdf"));
  ASSERT_EQ(beside->waypoints.size(), 2u);
  EXPECT_TRUE(beside->waypoints.at("Dock").isApprox(Vec3(1.5, -2, 0)));
  EXPECT_TRUE(beside->waypoints.at("Roof").isApprox(Vec3(0, 0, 3.25)));

  const auto given = load_world(fixture("frames.sdf"), {{}, fixture("other.waypoints.yaml"), nullptr});
  ASSERT_EQ(given->waypoints.size(), 1u);
  EXPECT_TRUE(given->waypoints.at("Elsewhere").isApprox(Vec3(7, 8, 9)));
}

TEST(WorldLoader, InvalidInertiaOnAStaticModelAndANonStaticModelAreWarnings) {
  const auto world = load_world(fixture("static_inertia.sdf"));
  EXPECT_EQ(world->shapes.size(), 2u);
  ASSERT_EQ(world->warnings.size(), 2u);
  EXPECT_THAT(world->warnings[0], AllOf(HasSubstr("model 'slab' / link 'link'"), HasSubstr("invalid inertia")));
  EXPECT_THAT(world->warnings[1], AllOf(HasSubstr("model 'pushcart'"), HasSubstr("not static")));
}

TEST(WorldLoader, UnknownModelUriNamesFileElementAndSearchedDirectories) {
  const auto extra = test::fixtures_dir() / "meshes";
  const auto e = load_error(fixture("unknown_model.sdf"), {{extra}, {}, nullptr});
  EXPECT_EQ(e.file(), fixture("unknown_model.sdf").string());
  EXPECT_EQ(e.element(), "/sdf/world[@name=\"unknown\"]/include[1]/uri");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("line 9"), HasSubstr("unknown model 'no_such_model'"),
                                 HasSubstr("model://no_such_model"), HasSubstr(extra.string()),
                                 HasSubstr(fixture_models().lexically_normal().string())));
}

TEST(WorldLoader, MalformedXmlNamesFileLineAndElement) {
  const auto e = load_error(fixture("malformed.sdf"));
  EXPECT_EQ(e.file(), fixture("malformed.sdf").string());
  EXPECT_EQ(e.element(), "XML line 6, <link>"); // the element left open
  EXPECT_THAT(e.message(), HasSubstr("malformed XML"));
}

TEST(WorldLoader, BadValueNamesTheInnermostElement) {
  const auto e = load_error(fixture("bad_value.sdf"));
  EXPECT_EQ(e.file(), fixture("bad_value.sdf").string());
  EXPECT_THAT(e.element(), AllOf(HasSubstr("collision[@name=\"c\"]"), ::testing::EndsWith("/box/size")));
  EXPECT_THAT(e.message(), AllOf(HasSubstr("line 10"), HasSubstr("<size>"), HasSubstr("Unable to set value [1 one 1")));
  EXPECT_THAT(e.message(), ::testing::Not(HasSubstr("'robot' element")));
}

TEST(WorldLoader, MissingMeshNamesTheCollision) {
  const auto e = load_error(fixture("missing_mesh.sdf"));
  EXPECT_EQ(e.file(), fixture("missing_mesh.sdf").string());
  EXPECT_EQ(e.element(), "model 'holder' / link 'link' / collision 'shell' / mesh");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("no_such_mesh.obj"), HasSubstr("fixture_mesh")));
}

TEST(WorldLoader, IncludeOfAFolderWithoutAModelNamesTheInclude) {
  const auto e = load_error(fixture("hollow_include.sdf"));
  EXPECT_EQ(e.file(), fixture("hollow_include.sdf").string());
  EXPECT_EQ(e.element(), "/sdf/world[@name=\"hollow\"]/include[0]/uri");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("line 5"), HasSubstr("model.config")));
}

TEST(WorldLoader, MissingWorldFile) {
  const auto e = load_error(fixture("nowhere.sdf"));
  EXPECT_EQ(e.file(), fixture("nowhere.sdf").string());
  EXPECT_THAT(e.message(), HasSubstr("does not exist"));
}

TEST(WorldLoader, AWorldThatIsNotUtf8NamesItsLine) {
  test::ScratchDir dir;
  const fs::path file = dir.write("w.sdf", "<sdf version=\"1.6\">\n<world name=\"\xC3\"/></sdf>");
  const auto e = load_error(file);
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.element(), "XML line 2");
  EXPECT_THAT(e.message(), HasSubstr("is not UTF-8 text"));
}

TEST(WorldLoader, BadWaypointsFileNamesTheEntry) {
  const auto e = load_error(fixture("frames.sdf"), {{}, fixture("bad_waypoints.yaml"), nullptr});
  EXPECT_EQ(e.file(), fixture("bad_waypoints.yaml").string());
  EXPECT_EQ(e.element(), "waypoints/Gate");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("[x, y, z]"), HasSubstr("line 4")));
}

TEST(StaticWorld, EmptyWorldIsAFloorAndItsWaypoints) {
  const auto world = make_empty_world({{"A", Vec3(1, 2, 0)}});
  ASSERT_EQ(world->shapes.size(), 1u);
  EXPECT_EQ(world->shapes[0].kind, ShapeKind::plane);
  EXPECT_TRUE(world->shapes[0].size.isApprox(Vec3::UnitZ()));
  EXPECT_EQ(world->shapes[0].plane_offset, 0.0);
  EXPECT_TRUE(world->extent.isEmpty());
  EXPECT_EQ(world->triangle_count(), 0u);
  EXPECT_TRUE(world->waypoints.at("A").isApprox(Vec3(1, 2, 0)));
  EXPECT_TRUE(world->source_file.empty());
}

} // namespace
} // namespace hemuro::physics
