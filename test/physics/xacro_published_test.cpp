// Three xacro packages written in the style of published robot descriptions (a differential-drive
// base with wheel and inertia macros, a robot mounting a sensor package's macros through an include
// with a namespace, a robot configured by its arguments), each expanded and compared element by
// element with the URDF that xacro 1.14 writes for it, written by hand (test/physics/fixtures/xacro).

#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/xacro.hpp"

#include "asset_test_support.hpp"
#include "xml_compare.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hemuro::physics {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path xacro_dir = test::fixtures_dir() / "xacro";
const fs::path workspace = xacro_dir / "ws";
const fs::path bases = workspace / "src" / "hemuro_bases";

std::string expected(const std::string& name) {
  std::ifstream in(xacro_dir / "expected" / name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Sets an environment variable for one test, as it was before afterwards.
class Environment {
public:
  Environment(const char* name, const char* value) : name_(name) {
    if (const char* before = std::getenv(name)) before_ = before;
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~Environment() {
    if (before_) setenv(name_, before_->c_str(), 1);
    else unsetenv(name_);
  }

private:
  const char* name_;
  std::optional<std::string> before_;
};

std::vector<std::string> link_names(const RobotGeometry& robot) {
  std::vector<std::string> names;
  for (const auto& l : robot.links) names.push_back(l.name);
  return names;
}

TEST(XacroPublishedStyle, DifferentialDriveBaseEqualsTheHandWrittenUrdf) {
  const fs::path file = bases / "diff_drive_description" / "urdf" / "diff_drive.urdf.xacro";
  const auto expansion = expand_xacro(file, {{}, robot_package_paths(file, {})});
  EXPECT_EQ(test::compare_xml(expected("diff_drive.urdf"), expansion.xml), "");
  EXPECT_EQ(expansion.files.size(), 2u) << "the base and its included inertia macros";

  const auto robot = load_urdf(file, robot_package_paths(file, {}));
  EXPECT_EQ(robot->name, "diff_drive");
  EXPECT_THAT(link_names(*robot), ::testing::ElementsAre("base_footprint", "base_link", "left_wheel_link",
                                                         "right_wheel_link", "rear_caster_link"));
  EXPECT_NEAR(robot->total_mass, 6.5 + 2 * 0.5 + 0.1, 1e-12);
}

TEST(XacroPublishedStyle, SensorMacrosIncludedInANamespaceFromAPackageFoundBelowTheSearchPath) {
  // hemuro_sensors lives in ws/src/drivers/sensors/hemuro_sensors_pkg: found by its package.xml's <name>.
  const fs::path file = bases / "sensor_robot_description" / "urdf" / "sensor_robot.urdf.xacro";
  const auto expansion = expand_xacro(file, {{}, {workspace}});
  EXPECT_EQ(test::compare_xml(expected("sensor_robot.urdf"), expansion.xml), "");
}

TEST(XacroPublishedStyle, RosPackagePathIsSearchedRecursivelyAsRospackDoes) {
  const fs::path file = bases / "sensor_robot_description" / "urdf" / "sensor_robot.urdf.xacro";
  {
    Environment path("ROS_PACKAGE_PATH", nullptr);
    try {
      load_urdf(file, robot_package_paths(file, {}));
      FAIL() << "hemuro_sensors should not be found without ROS_PACKAGE_PATH";
    } catch (const LoadError& e) {
      EXPECT_THAT(e.what(), HasSubstr("$(find hemuro_sensors)"));
      EXPECT_THAT(e.what(), HasSubstr("unknown package 'hemuro_sensors'"));
      EXPECT_THAT(e.what(), HasSubstr("line 5"));
    }
  }
  Environment path("ROS_PACKAGE_PATH", ("/no/such/folder:" + workspace.string()).c_str());
  const auto robot = load_urdf(file, robot_package_paths(file, {}));
  EXPECT_THAT(link_names(*robot), ::testing::ElementsAre("base_link", "front_laser_link", "laser_link", "corner_marker"));
}

TEST(XacroPublishedStyle, ArgumentsAndConditionalsShapeTheRobot) {
  const fs::path file = bases / "configurable_description" / "urdf" / "configurable.urdf.xacro";
  Environment maker("HEMURO_XACRO_TEST_MAKER", "acme");
  {
    Environment color("HEMURO_XACRO_TEST_COLOR", nullptr);
    EXPECT_EQ(test::compare_xml(expected("configurable_defaults.urdf"), expand_xacro(file, {}).xml), "");
  }
  Environment color("HEMURO_XACRO_TEST_COLOR", "red");
  const std::map<std::string, std::string> args = {{"prefix", "r1_"}, {"arm", "true"}, {"wheel_count", "6"}};
  EXPECT_EQ(test::compare_xml(expected("configurable_r1_arm_6.urdf"), expand_xacro(file, {args, {}}).xml), "");

  MeshLoader meshes;
  const auto robot = load_urdf(file, {}, meshes, args);
  EXPECT_EQ(robot->links.size(), 1u + 6u + 1u + 2u) << "the base, six wheels, the arm, two markers";
  EXPECT_EQ(robot->links.front().name, "r1_base_link");
}

TEST(XacroPublishedStyle, AnUnsetEnvironmentVariableIsAnErrorNamingItAndTheLine) {
  const fs::path file = bases / "configurable_description" / "urdf" / "configurable.urdf.xacro";
  Environment maker("HEMURO_XACRO_TEST_MAKER", nullptr);
  try {
    expand_xacro(file, {});
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("configurable.urdf.xacro: line 125"));
    EXPECT_THAT(e.what(), HasSubstr("environment variable 'HEMURO_XACRO_TEST_MAKER' is not set"));
    EXPECT_THAT(e.what(), HasSubstr("property 'maker', set at "));
    EXPECT_THAT(e.what(), HasSubstr("configurable.urdf.xacro line 13)"));
  }
}

} // namespace
} // namespace hemuro::physics
