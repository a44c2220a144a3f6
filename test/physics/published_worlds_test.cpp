// Published Gazebo worlds load as they are (issue 11, item 1), and broken or
// hostile worlds end in a LoadError naming the file and the element (issue 9).

#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/world_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>

namespace hemuro::physics {
namespace {

using test::ScratchDir;
using ::testing::AllOf;
using ::testing::Contains;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path published() { return test::fixtures_dir() / "worlds" / "published"; }

LoadError world_error(const fs::path& file, const WorldLoadOptions& options = {}) {
  try {
    load_world(file, options);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for " << file;
  return LoadError("", "", "");
}

std::string model_sdf(const std::string& name, const std::string& body) {
  return "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"" + name + "\"><static>true</static>" + body +
         "</model></sdf>";
}
std::string box_link(const std::string& size = "1 1 1") {
  return "<link name=\"l\"><collision name=\"c\"><geometry><box><size>" + size + "</size></box></geometry></collision></link>";
}
std::string world_sdf(const std::string& body, const std::string& name = "w") {
  return "<?xml version=\"1.0\"?><sdf version=\"1.7\"><world name=\"" + name + "\">" + body + "</world></sdf>";
}
void write_model(const ScratchDir& dir, const std::string& name, const std::string& sdf) {
  dir.write("models/" + name + "/model.config",
            "<?xml version=\"1.0\"?><model><name>" + name + "</name><sdf version=\"1.7\">model.sdf</sdf></model>");
  dir.write("models/" + name + "/model.sdf", sdf);
}

// An environment variable set for one scope.
class ScopedEnv {
public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

private:
  const char* name_;
  std::optional<std::string> old_;
};

std::size_t shapes_of_kind(const StaticWorld& world, ShapeKind kind) {
  return std::count_if(world.shapes.begin(), world.shapes.end(), [&](const Shape& s) { return s.kind == kind; });
}

// ---- published worlds

TEST(PublishedWorld, DefaultNamedWorldWithBuiltInsAndAWhitespaceColladaLoads) {
  const auto world = load_world(published() / "published.world");
  EXPECT_EQ(world->name, "default");
  EXPECT_EQ(shapes_of_kind(*world, ShapeKind::plane), 1u); // model://ground_plane, not supplied by the fixture
  ASSERT_EQ(shapes_of_kind(*world, ShapeKind::mesh), 2u);  // the Collada box, placed twice
  EXPECT_EQ(shapes_of_kind(*world, ShapeKind::box), 4u);   // the fence
  EXPECT_EQ(world->triangle_count(), 24u);
  // The real geometry: box_a spans x 3.5..4.5 (the mesh's x 0.5..1.5 moved 3 m east), z 0..0.5.
  const auto box_a = std::find_if(world->shapes.begin(), world->shapes.end(),
                                  [](const Shape& s) { return s.origin.starts_with("model 'box_a'"); });
  ASSERT_NE(box_a, world->shapes.end());
  Eigen::AlignedBox3d bounds;
  for (const auto& v : box_a->mesh->vertices) bounds.extend(box_a->pose * v.cast<double>());
  EXPECT_NEAR(bounds.min().x(), 3.5, 1e-4);
  EXPECT_NEAR(bounds.max().x(), 4.5, 1e-4);
  EXPECT_NEAR(bounds.max().z(), 0.5, 1e-4);
  EXPECT_EQ(world->waypoints.size(), 4u);
}

TEST(PublishedWorld, ColladaColourWhitespaceIsNormalisedInMemory) {
  const auto mesh = read_mesh(published() / "models" / "whitespace_box" / "meshes" / "box.dae");
  EXPECT_EQ(mesh->triangles.size(), 12u);
}

TEST(PublishedWorld, WorldNamedWorldIsToleratedWithAWarning) {
  ScratchDir dir;
  const auto world =
    load_world(dir.write("w.sdf", world_sdf("<model name=\"m\"><static>true</static>" + box_link() + "</model>", "world")));
  EXPECT_EQ(world->name, "world");
  EXPECT_EQ(world->shapes.size(), 1u);
  EXPECT_THAT(world->warnings, Contains(HasSubstr("'world' is reserved")));
}

TEST(PublishedWorld, AModelOnTheSearchPathTakesPrecedenceOverTheBuiltIn) {
  ScratchDir dir;
  write_model(dir, "ground_plane", model_sdf("ground_plane", box_link("10 10 0.1")));
  const auto world = load_world(dir.write("w.sdf", world_sdf("<include><uri>model://ground_plane</uri></include>")));
  ASSERT_EQ(world->shapes.size(), 1u);
  EXPECT_EQ(world->shapes[0].kind, ShapeKind::box);
}

TEST(PublishedWorld, GazeboEnvironmentPathsAreSearched) {
  ScratchDir dir;
  write_model(dir, "far_box", model_sdf("far_box", box_link()));
  const auto file = dir.write("elsewhere/worlds/w.sdf", world_sdf("<include><uri>model://far_box</uri></include>"));
  for (const char* variable : {"GAZEBO_MODEL_PATH", "GZ_SIM_RESOURCE_PATH", "IGN_GAZEBO_RESOURCE_PATH"}) {
    ScopedEnv env(variable, "/nonexistent:" + (dir.path() / "models").string());
    EXPECT_EQ(load_world(file)->shapes.size(), 1u) << variable;
  }
  EXPECT_THAT(world_error(file).message(), HasSubstr("unknown model 'far_box'"));
  WorldLoadOptions without;
  without.use_environment = false;
  ScopedEnv env("GAZEBO_MODEL_PATH", (dir.path() / "models").string());
  EXPECT_THAT(world_error(file, without).message(), HasSubstr("unknown model 'far_box'"));
}

TEST(PublishedWorld, EveryFailingCollisionMeshIsReportedAtOnce) {
  ScratchDir dir;
  dir.write("models/broken/meshes/garbage.stl", "solid nothing useful\n");
  write_model(dir, "broken",
              model_sdf("broken",
                        "<link name=\"l\">"
                        "<collision name=\"a\"><geometry><mesh><uri>model://broken/meshes/missing.obj</uri></mesh></geometry></collision>"
                        "<collision name=\"b\"><geometry><mesh><uri>model://broken/meshes/garbage.stl</uri></mesh></geometry></collision>"
                        "<collision name=\"c\"><geometry><mesh><uri>model://nowhere/m.dae</uri></mesh></geometry></collision>"
                        "</link>"));
  const auto e = world_error(dir.write("w.sdf", world_sdf("<include><uri>model://broken</uri></include>")));
  EXPECT_THAT(e.message(), AllOf(HasSubstr("3 collision meshes cannot be loaded"), HasSubstr("missing.obj"),
                                 HasSubstr("garbage.stl"), HasSubstr("unknown model 'nowhere'"),
                                 HasSubstr("--model-path or GAZEBO_MODEL_PATH")));
  EXPECT_THAT(e.element(), HasSubstr("collision 'a'"));
}

TEST(PublishedWorld, AVisualOnlyMeshNeverBlocksALoad) {
  ScratchDir dir;
  const auto world = load_world(dir.write(
    "w.sdf", world_sdf("<model name=\"m\"><static>true</static><link name=\"l\">"
                       "<visual name=\"v\"><geometry><mesh><uri>model://nowhere/visual.dae</uri></mesh></geometry></visual>"
                       "<collision name=\"c\"><geometry><box><size>1 1 1</size></box></geometry></collision></link></model>")));
  EXPECT_EQ(world->shapes.size(), 1u);
}

TEST(PublishedWorld, AbsurdPosesAreWarnedAboutAndKeptOutOfTheExtent) {
  ScratchDir dir;
  const auto world = load_world(
    dir.write("w.sdf", world_sdf("<model name=\"near\"><static>true</static>" + box_link() +
                                 "</model><model name=\"far\"><static>true</static><pose>0 0 -7.6e8 0 0 0</pose>" +
                                 box_link() + "</model>")));
  EXPECT_EQ(world->shapes.size(), 2u);
  EXPECT_NEAR(world->extent.min().z(), -0.5, 1e-9);
  EXPECT_NEAR(world->extent.max().z(), 0.5, 1e-9);
  EXPECT_THAT(world->warnings, Contains(AllOf(HasSubstr("model 'far'"), HasSubstr("absurd pose"))));
}

TEST(PublishedWorld, RepeatedModelsReadOnceGiveTheShapesOfAWholeRead) {
  ScratchDir dir;
  write_model(dir, "shelf",
              model_sdf("shelf", "<pose>0 0 0.5 0 0 0</pose>" + box_link("2 0.5 1") +
                                   "<model name=\"inner\"><pose>0.1 0 0 0 0 0.3</pose>" + box_link("0.2 0.2 0.2") + "</model>"));
  std::string body = "<include><uri>model://shelf</uri><name>lone</name></include>";
  for (int i = 0; i < 8; ++i)
    body += "<include><uri>model://shelf</uri><name>s" + std::to_string(i) + "</name><pose>" + std::to_string(i) +
            " 1 0 0 0 " + std::to_string(0.1 * i) + "</pose></include>";
  for (int i = 0; i < 3; ++i)
    body += "<model name=\"b" + std::to_string(i) + "\"><static>true</static><pose>-3 " + std::to_string(i) +
            " 0 0 0 0</pose>" + box_link() + "</model>";
  const auto file = dir.write("w.sdf", world_sdf(body));
  WorldLoadOptions whole_options;
  whole_options.share_repeated_models = false;
  const auto shared = load_world(file);
  const auto whole = load_world(file, whole_options);
  ASSERT_EQ(shared->shapes.size(), whole->shapes.size());
  ASSERT_EQ(shared->shapes.size(), 9u * 2 + 3);
  for (std::size_t i = 0; i < whole->shapes.size(); ++i) {
    EXPECT_EQ(shared->shapes[i].origin, whole->shapes[i].origin);
    EXPECT_TRUE(shared->shapes[i].pose.isApprox(whole->shapes[i].pose, 1e-12)) << whole->shapes[i].origin;
    EXPECT_EQ(shared->shapes[i].size, whole->shapes[i].size);
  }
}

// ---- hostile worlds

TEST(HostileWorld, UnknownModelInsideAnIncludedModelNamesTheIncludingFile) {
  ScratchDir dir;
  write_model(dir, "outer", model_sdf("outer", box_link() + "<include><uri>model://nowhere</uri></include>"));
  const auto e = world_error(dir.write("w.sdf", world_sdf("<include><uri>model://outer</uri></include>")));
  EXPECT_EQ(e.file(), (dir.path() / "models" / "outer" / "model.sdf").string());
  EXPECT_THAT(e.element(), HasSubstr("<include> at XML line 1"));
  EXPECT_THAT(e.message(), HasSubstr("unknown model 'nowhere'"));
}

TEST(HostileWorld, SelfRecursiveIncludeIsAnError) {
  ScratchDir dir;
  write_model(dir, "selfy", model_sdf("selfy", box_link() + "<include><uri>model://selfy</uri><name>again</name></include>"));
  const auto e = world_error(dir.write("w.sdf", world_sdf("<include><uri>model://selfy</uri></include>")));
  EXPECT_THAT(e.message(), HasSubstr("'model://selfy' includes itself"));
}

TEST(HostileWorld, NonPositiveSizesAreErrors) {
  ScratchDir dir;
  const auto e =
    world_error(dir.write("w.sdf", world_sdf("<model name=\"m\"><static>true</static>" + box_link("-1 1 1") + "</model>")));
  EXPECT_EQ(e.element(), "model 'm' / link 'l' / collision 'c' / box");
  EXPECT_THAT(e.message(), HasSubstr("finite and positive"));
}

TEST(HostileWorld, DeeplyNestedWorldIsAnError) {
  ScratchDir dir;
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<x>";
  for (int i = 0; i < 100000; ++i) deep += "</x>";
  EXPECT_THAT(world_error(dir.write("w.sdf", world_sdf(deep))).message(), HasSubstr("nest more than"));
}

TEST(HostileWorld, TenThousandSmallModelsLoad) {
  ScratchDir dir;
  std::string body;
  for (int i = 0; i < 10000; ++i)
    body += "<model name=\"m" + std::to_string(i) + "\"><static>true</static><pose>" + std::to_string(i % 100) + " " +
            std::to_string(i / 100) + " 0 0 0 0</pose>" + box_link("0.2 0.2 0.5") + "</model>";
  const auto world = load_world(dir.write("w.sdf", world_sdf(body)));
  ASSERT_EQ(world->shapes.size(), 10000u);
  EXPECT_EQ(world->shapes[9999].origin, "model 'm9999' / link 'l' / collision 'c'");
  EXPECT_NEAR(world->extent.max().x(), 99.1, 1e-9);
}

TEST(HostileWorld, MoreModelInstancesThanTheLimit) {
  ScratchDir dir;
  std::string body;
  for (int i = 0; i < 30; ++i)
    body += "<model name=\"m" + std::to_string(i) + "\"><static>true</static>" + box_link() + "</model>";
  AssetLimits limits;
  limits.max_world_models = 20;
  WorldLoadOptions options;
  options.meshes = std::make_shared<MeshLoader>(limits);
  EXPECT_THAT(world_error(dir.write("w.sdf", world_sdf(body)), options).message(),
              HasSubstr("more than 20 model instances"));
}

TEST(HostileWorld, PlyWithOutOfRangeIndicesAsAWorldMesh) {
  ScratchDir dir;
  dir.write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 99999\n");
  const auto e = world_error(
    dir.write("w.sdf", world_sdf("<model name=\"m\"><static>true</static><link name=\"l\"><collision name=\"c\"><geometry>"
                                 "<mesh><uri>bad.ply</uri></mesh></geometry></collision></link></model>")));
  EXPECT_EQ(e.element(), "model 'm' / link 'l' / collision 'c' / mesh");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("bad.ply"), HasSubstr("out of range")));
}

} // namespace
} // namespace hemuro::physics
