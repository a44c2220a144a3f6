#include "physics/load_error.hpp"
#include "physics/uri_resolver.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::physics {
namespace {

using test::ScratchDir;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

class UriResolverTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir.write("ws/src/robot_pkg/meshes/base.stl", "x");
    dir.write("overlay/robot_pkg/urdf/robot.urdf", "x");
    dir.write("models/shelf/model.sdf", "x");
    dir.write("models/shelf/meshes/shelf.dae", "x");
    dir.write("other_models/crate/model.sdf", "x");
    dir.write("world/meshes/floor.obj", "x");
    dir.write("world/world.sdf", "x");
  }
  ScratchDir dir;
};

TEST_F(UriResolverTest, PackageFromAParentDirectory) {
  UriResolver r({{dir.path() / "ws" / "src"}, {}});
  EXPECT_EQ(r.resolve("package://robot_pkg/meshes/base.stl", dir.path() / "a.urdf", "link 'x'"),
            (dir.path() / "ws/src/robot_pkg/meshes/base.stl").lexically_normal());
}

TEST_F(UriResolverTest, PackageFromADirectoryNamedLikeThePackage) {
  UriResolver r({{dir.path() / "ws" / "src" / "robot_pkg/"}, {}});
  EXPECT_EQ(r.resolve("package://robot_pkg/meshes/base.stl", dir.path() / "a.urdf", ""),
            (dir.path() / "ws/src/robot_pkg/meshes/base.stl").lexically_normal());
}

TEST_F(UriResolverTest, PackageSearchesEveryDirectoryServingIt) {
  UriResolver r({{dir.path() / "ws" / "src", dir.path() / "overlay"}, {}});
  EXPECT_EQ(r.resolve("package://robot_pkg/urdf/robot.urdf", dir.path() / "a.urdf", ""),
            (dir.path() / "overlay/robot_pkg/urdf/robot.urdf").lexically_normal());
}

TEST_F(UriResolverTest, ModelUrisFollowTheGazeboModelPath) {
  UriResolver r({{}, {dir.path() / "other_models", dir.path() / "models"}});
  EXPECT_EQ(r.resolve("model://shelf/meshes/shelf.dae", dir.path() / "w.sdf", ""),
            (dir.path() / "models/shelf/meshes/shelf.dae").lexically_normal());
  EXPECT_EQ(r.resolve("model://crate", dir.path() / "w.sdf", ""), (dir.path() / "other_models/crate").lexically_normal());
}

TEST_F(UriResolverTest, RelativeAndFileUrisAreRelativeToTheReferencingFile) {
  UriResolver r({});
  const fs::path world = dir.path() / "world" / "world.sdf";
  const fs::path floor = (dir.path() / "world/meshes/floor.obj").lexically_normal();
  EXPECT_EQ(r.resolve("meshes/floor.obj", world, ""), floor);
  EXPECT_EQ(r.resolve("file://meshes/floor.obj", world, ""), floor);
  EXPECT_EQ(r.resolve("file://" + floor.string(), dir.path() / "elsewhere.sdf", ""), floor);
  EXPECT_EQ(r.resolve(floor.string(), dir.path() / "elsewhere.sdf", ""), floor);
}

TEST_F(UriResolverTest, UnknownPackageNamesFileElementUriAndDirectories) {
  UriResolver r({{dir.path() / "ws" / "src", dir.path() / "overlay"}, {}});
  try {
    r.resolve("package://no_such_pkg/meshes/base.stl", "robots/a.urdf", "link 'base' / collision 0 / mesh");
    FAIL() << "no LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "robots/a.urdf");
    EXPECT_EQ(e.element(), "link 'base' / collision 0 / mesh");
    EXPECT_THAT(e.message(), HasSubstr("unknown package 'no_such_pkg'"));
    EXPECT_THAT(e.message(), HasSubstr("package://no_such_pkg/meshes/base.stl"));
    EXPECT_THAT(e.message(), HasSubstr((dir.path() / "ws" / "src").string()));
    EXPECT_THAT(e.message(), HasSubstr((dir.path() / "overlay").string()));
  }
}

TEST_F(UriResolverTest, MissingFileInAKnownPackageSaysWhereItLooked) {
  UriResolver r({{dir.path() / "ws" / "src"}, {}});
  const auto result = r.try_resolve("package://robot_pkg/meshes/missing.stl", dir.path() / "a.urdf");
  EXPECT_FALSE(result.ok());
  EXPECT_THAT(result.error, HasSubstr("no file 'meshes/missing.stl' in package 'robot_pkg'"));
  EXPECT_THAT(result.error, HasSubstr((dir.path() / "ws/src/robot_pkg").string()));
}

TEST_F(UriResolverTest, UnknownModelAndMissingRelativeFileAndUnsupportedScheme) {
  UriResolver r({{}, {dir.path() / "models"}});
  EXPECT_THAT(r.try_resolve("model://no_such_model", dir.path() / "w.sdf").error,
              HasSubstr("unknown model 'no_such_model'"));
  EXPECT_THAT(r.try_resolve("meshes/nothing.obj", dir.path() / "world" / "world.sdf").error,
              HasSubstr("does not exist"));
  EXPECT_THAT(r.try_resolve("https://example.org/a.dae", dir.path() / "w.sdf").error,
              HasSubstr("unsupported URI scheme 'https://'"));
  EXPECT_THAT(r.try_resolve("model://shelf", dir.path() / "w.sdf").error, ::testing::IsEmpty());
}

TEST_F(UriResolverTest, PackagesBelowTheSearchFoldersAreFoundByTheirPackageXmlAsRospackFindsThem) {
  const auto manifest = [](const std::string& name) { return "<package format=\"2\"><name>" + name + "</name></package>"; };
  dir.write("crawl/a_hidden/.git/pkg_a/package.xml", manifest("pkg_a"));          // hidden folders are skipped
  dir.write("crawl/b_ignored/CATKIN_IGNORE", "");
  dir.write("crawl/b_ignored/pkg_a/package.xml", manifest("pkg_a"));              // so are CATKIN_IGNOREd ones
  dir.write("crawl/c_nosubdirs/rospack_nosubdirs", "");
  dir.write("crawl/c_nosubdirs/deeper/pkg_b/package.xml", manifest("pkg_b"));
  dir.write("crawl/d_src/group/folder_of_pkg_a/package.xml", manifest("pkg_a"));
  dir.write("crawl/d_src/group/folder_of_pkg_a/meshes/a.stl", "x");
  dir.write("crawl/d_src/group/folder_of_pkg_a/inner/package.xml", manifest("pkg_inner"));  // not below a package
  dir.write("crawl/e_later/pkg_a/package.xml", manifest("pkg_a"));                 // the first one found wins
  dir.write("crawl/f_old/old_pkg/manifest.xml", "<package/>");                     // rosbuild: named by its folder
  UriResolver r({{dir.path() / "crawl"}, {}});
  EXPECT_EQ(r.resolve("package://pkg_a/meshes/a.stl", dir.path() / "a.urdf", ""),
            (dir.path() / "crawl/d_src/group/folder_of_pkg_a/meshes/a.stl").lexically_normal());
  EXPECT_EQ(r.find_package("old_pkg").path, (dir.path() / "crawl/f_old/old_pkg").lexically_normal());
  EXPECT_THAT(r.find_package("pkg_b").error, HasSubstr("unknown package 'pkg_b'"));
  EXPECT_THAT(r.find_package("pkg_inner").error, HasSubstr("and their sub-folders for a package.xml"));
}

TEST_F(UriResolverTest, RobotPackagePathsAreTheGivenOnesTheFilesFoldersAndRosPackagePath) {
  setenv("ROS_PACKAGE_PATH", "/from/env/a:/from/env/b", 1);
  const auto paths = robot_package_paths("pkg/urdf/robot.urdf", {"given"});
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_THAT(paths, ::testing::ElementsAre(fs::path("given"), fs::path("pkg/urdf"), fs::path("pkg"),
                                            fs::path("/from/env/a"), fs::path("/from/env/b")));
}

} // namespace
} // namespace hemuro::physics
