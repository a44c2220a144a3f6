#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"

#include "asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

namespace hemuro::physics {
namespace {

using ::testing::AllOf;
using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path fixture(const std::string& name) { return test::fixtures_dir() / "urdf" / name; }
std::vector<fs::path> fixture_packages() { return {test::fixtures_dir() / "urdf" / "packages"}; }

std::vector<std::string> link_names(const RobotGeometry& robot) {
  std::vector<std::string> names;
  for (const auto& l : robot.links) names.push_back(l.name);
  return names;
}

const LinkGeometry& link(const RobotGeometry& robot, const std::string& name) {
  auto it = std::find_if(robot.links.begin(), robot.links.end(), [&](const auto& l) { return l.name == name; });
  if (it == robot.links.end()) throw std::runtime_error("no link " + name);
  return *it;
}

std::size_t warnings_about(const RobotGeometry& robot, const std::string& a, const std::string& b) {
  return std::count_if(robot.warnings.begin(), robot.warnings.end(), [&](const std::string& w) {
    return w.find(a) != std::string::npos && w.find(b) != std::string::npos;
  });
}

LoadError load_error(const fs::path& file, const std::vector<fs::path>& packages = fixture_packages()) {
  try {
    load_urdf(file, packages);
  } catch (const LoadError& e) {
    return e;
  }
  throw std::runtime_error("no LoadError for " + file.string());
}

// ---- the project's own robots

TEST(AuthoredUrdf, GenericUgv) {
  const auto robot = load_urdf(test::models_urdf_dir() / "generic_ugv.urdf", {});
  EXPECT_EQ(robot->name, "generic_ugv");
  EXPECT_EQ(robot->root_link, "base_link");
  EXPECT_THAT(link_names(*robot), ElementsAre("base_link", "left_wheel", "right_wheel", "caster", "sensor"));
  EXPECT_EQ(robot->joints.size(), 4u);
  EXPECT_NEAR(robot->total_mass, 10.0, 1e-9);
  EXPECT_NEAR(robot->footprint_radius, 0.25, 0.002); // 0.5 m across
  EXPECT_NEAR(robot->extent.sizes().x(), 0.50, 0.002);
  EXPECT_NEAR(robot->extent.sizes().y(), 0.50, 0.002);
  EXPECT_NEAR(robot->extent.min().z(), 0.0, 1e-9);
  EXPECT_NEAR(robot->extent.max().z(), 0.30, 1e-9);
  EXPECT_TRUE(robot->warnings.empty()) << robot->warnings.front();
}

TEST(AuthoredUrdf, Pioneer3dx) {
  const auto robot = load_urdf(test::models_urdf_dir() / "p3dx.urdf", {});
  EXPECT_EQ(robot->name, "p3dx");
  EXPECT_THAT(link_names(*robot),
              ElementsAre("base_link", "left_wheel", "right_wheel", "caster_swivel", "caster_wheel"));
  EXPECT_NEAR(robot->total_mass, 9.0, 1e-9);
  EXPECT_NEAR(link(*robot, "base_link").mass, 7.6, 1e-9);
  // 455 x 381 x 237 mm with the wheels
  EXPECT_NEAR(robot->extent.sizes().x(), 0.455, 0.001);
  EXPECT_NEAR(robot->extent.sizes().y(), 0.381, 0.001);
  EXPECT_NEAR(robot->extent.min().z(), 0.0, 1e-6);
  EXPECT_NEAR(robot->extent.max().z(), 0.237, 1e-6);
  // two 195 mm drive wheels
  const Shape& wheel = link(*robot, "left_wheel").collisions.at(0);
  EXPECT_EQ(wheel.kind, ShapeKind::cylinder);
  EXPECT_NEAR(2 * wheel.size.x(), 0.195, 1e-9);
  EXPECT_NEAR(wheel.pose.translation().y(), 0.167, 1e-9);
  EXPECT_NEAR(std::abs(wheel.pose.linear().col(2).y()), 1.0, 1e-9); // axle along y
  EXPECT_GT(robot->footprint_radius, 0.28);
  EXPECT_LT(robot->footprint_radius, 0.31);
  EXPECT_TRUE(robot->warnings.empty()) << robot->warnings.front();
}

TEST(AuthoredUrdf, Rosbot2) {
  const auto robot = load_urdf(test::models_urdf_dir() / "rosbot2.urdf", {});
  EXPECT_EQ(robot->name, "rosbot2");
  EXPECT_EQ(robot->links.size(), 7u);
  EXPECT_NEAR(robot->total_mass, 2.84, 1e-9);
  std::size_t wheels = 0;
  for (const auto& l : robot->links)
    if (l.name.ends_with("_wheel")) {
      ++wheels;
      EXPECT_NEAR(2 * l.collisions.at(0).size.x(), 0.085, 1e-9) << l.name;
    }
  EXPECT_EQ(wheels, 4u);
  EXPECT_NEAR(robot->extent.sizes().x(), 0.200, 0.002);
  EXPECT_NEAR(robot->extent.sizes().y(), 0.235, 0.002);
  EXPECT_NEAR(robot->extent.max().z(), 0.220, 0.002);
  EXPECT_GT(robot->footprint_radius, 0.14);
  EXPECT_LT(robot->footprint_radius, 0.16);
  EXPECT_TRUE(robot->warnings.empty()) << robot->warnings.front();
}

TEST(AuthoredUrdf, Clover) {
  const auto robot = load_urdf(test::models_urdf_dir() / "clover.urdf", {});
  EXPECT_EQ(robot->name, "clover");
  EXPECT_EQ(robot->links.size(), 6u);
  EXPECT_EQ(robot->joints.size(), 5u);
  EXPECT_NEAR(robot->total_mass, 0.9, 1e-9);
  // motors on a 0.25 m diagonal
  for (const auto& l : robot->links) {
    if (l.name.starts_with("rotor_")) {
      EXPECT_NEAR(l.collisions.at(0).pose.translation().head<2>().norm(), 0.125, 1e-6) << l.name;
    }
  }
  // guards of radius 0.07 around them
  EXPECT_NEAR(robot->footprint_radius, 0.195, 0.002);
  EXPECT_LT(robot->extent.max().z(), 0.13);
  EXPECT_TRUE(robot->warnings.empty()) << robot->warnings.front();
}

// ---- the real Pioneer from its package

TEST(RealUrdf, PioneerLoadsWithWarnings) {
  HEMURO_REQUIRE_REALDATA("p3dx_description");
  const auto file = test::realdata_dir() / "p3dx_description" / "urdf" / "pioneer3dx.urdf";
  MeshLoader meshes;
  const auto robot = load_urdf(file, {test::realdata_dir()}, meshes);
  EXPECT_EQ(robot->links.size(), 14u);
  EXPECT_EQ(robot->joints.size(), 13u);
  EXPECT_EQ(robot->root_link, "base_link");
  EXPECT_EQ(robot->links.front().name, "base_link");
  EXPECT_EQ(robot->links.at(1).name, "chassis"); // file order, not alphabetical
  EXPECT_EQ(meshes.files_read(), 2u);            // chassis.stl and top.stl are the only mesh collisions
  EXPECT_NEAR(robot->total_mass, 9.0 + 1.0 + 0.0001 + 2.5 + 2 * 0.51 + 0.1 + 0.1 + 0.01 + 1e-5, 1e-9);
  const Shape& chassis = link(*robot, "chassis").collisions.at(0);
  ASSERT_EQ(chassis.kind, ShapeKind::mesh);
  EXPECT_GT(chassis.mesh->triangles.size(), 100u);
  EXPECT_NEAR(chassis.pose.translation().z(), 0.148, 1e-9);
  // the real robot is about 0.45 x 0.38 m
  EXPECT_GT(robot->extent.sizes().x(), 0.40);
  EXPECT_LT(robot->extent.sizes().x(), 0.55);
  EXPECT_GT(robot->extent.sizes().y(), 0.30);
  EXPECT_LT(robot->extent.sizes().y(), 0.45);
  EXPECT_GT(robot->footprint_radius, 0.2);
  EXPECT_LT(robot->footprint_radius, 0.35);
  // its known faults are tolerated, each with a warning
  EXPECT_EQ(warnings_about(*robot, "link 'sonar'", "implausible inertial"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'right_hub'", "implausible inertial"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'center_wheel'", "implausible inertial"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'base_link'", "no <inertial>"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'battery0'", "no <collision>"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'chassis'", ""), 0u);
}

// ---- poses, order, meshes and warnings on a fixture

TEST(UrdfLoader, FixtureKeepsFileOrderAndComposesPoses) {
  const auto robot = load_urdf(fixture("warnings_and_poses.urdf"), fixture_packages());
  EXPECT_EQ(robot->name, "fixture_robot");
  EXPECT_EQ(robot->root_link, "zeta_base");
  EXPECT_THAT(link_names(*robot), ElementsAre("zeta_base", "alpha_arm", "mid_shell", "beta_frame", "gamma_flat"));
  ASSERT_EQ(robot->joints.size(), 4u);
  EXPECT_EQ(robot->joints[0].name, "arm_joint");
  EXPECT_EQ(robot->joints[0].type, "revolute");
  EXPECT_EQ(robot->joints[0].parent, "zeta_base");
  EXPECT_EQ(robot->joints[0].child, "alpha_arm");

  const Shape& tip = link(*robot, "alpha_arm").collisions.at(0);
  EXPECT_EQ(tip.kind, ShapeKind::sphere);
  EXPECT_TRUE(tip.pose.translation().isApprox(Vec3(1, 1, 0), 1e-9)) << tip.pose.translation().transpose();
  EXPECT_EQ(tip.origin, "link 'alpha_arm' / collision 0 'tip'");

  const Shape& shell = link(*robot, "mid_shell").collisions.at(0);
  ASSERT_EQ(shell.kind, ShapeKind::mesh);
  EXPECT_EQ(shell.mesh->triangles.size(), 4u);
  Eigen::AlignedBox3d mesh_box;
  for (const auto& v : shell.mesh->vertices) mesh_box.extend(shell.pose * v.cast<double>());
  EXPECT_TRUE(mesh_box.min().isApprox(Vec3(0, 0, 0.5), 1e-6));
  EXPECT_TRUE(mesh_box.max().isApprox(Vec3(0.1, 0.2, 0.8), 1e-6));

  EXPECT_NEAR(robot->total_mass, 3.5001, 1e-9);
  EXPECT_TRUE(robot->extent.min().isApprox(Vec3(-0.2, -0.1, -0.05), 1e-6)) << robot->extent.min().transpose();
  EXPECT_TRUE(robot->extent.max().isApprox(Vec3(1.05, 1.05, 0.8), 1e-6)) << robot->extent.max().transpose();
  EXPECT_NEAR(robot->footprint_radius, std::sqrt(2.0) + 0.05, 1e-6);
}

TEST(UrdfLoader, FixtureWarnsOfEachToleratedProblem) {
  const auto robot = load_urdf(fixture("warnings_and_poses.urdf"), fixture_packages());
  EXPECT_EQ(warnings_about(*robot, "link 'alpha_arm'", "times the most a body"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'mid_shell'", "triangle inequality"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'gamma_flat'", "not positive definite"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'beta_frame'", "no <inertial>"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'beta_frame'", "no <collision>"), 1u);
  EXPECT_EQ(warnings_about(*robot, "link 'zeta_base'", ""), 0u);
  EXPECT_EQ(robot->warnings.size(), 5u);
}

TEST(UrdfLoader, MeshCacheIsSharedAcrossLoads) {
  MeshLoader meshes;
  load_urdf(fixture("warnings_and_poses.urdf"), fixture_packages(), meshes);
  load_urdf(fixture("warnings_and_poses.urdf"), fixture_packages(), meshes);
  EXPECT_EQ(meshes.files_read(), 1u);
  EXPECT_EQ(meshes.cache_hits(), 1u);
}

// ---- errors

TEST(UrdfLoader, MalformedXmlNamesFileAndLine) {
  const auto e = load_error(fixture("malformed.urdf"));
  EXPECT_EQ(e.file(), fixture("malformed.urdf").string());
  EXPECT_THAT(e.element(), HasSubstr("XML line"));
  EXPECT_THAT(e.message(), HasSubstr("malformed XML"));
}

TEST(UrdfLoader, MissingMeshNamesLinkAndCollision) {
  const auto e = load_error(fixture("missing_mesh.urdf"));
  EXPECT_EQ(e.file(), fixture("missing_mesh.urdf").string());
  EXPECT_EQ(e.element(), "link 'base_link' / collision 1 'shell' / mesh");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("no_such_mesh.stl"), HasSubstr("fixture_pkg")));
}

TEST(UrdfLoader, UnknownPackageListsTheDirectoriesSearched) {
  const auto e = load_error(fixture("unknown_package.urdf"));
  EXPECT_EQ(e.file(), fixture("unknown_package.urdf").string());
  EXPECT_EQ(e.element(), "link 'base_link' / collision 0 / mesh");
  EXPECT_THAT(e.message(), AllOf(HasSubstr("unknown package 'no_such_pkg'"),
                                 HasSubstr(fixture_packages().front().string())));
}

TEST(UrdfLoader, NoLinksMissingFileAndBrokenTree) {
  const auto none = load_error(fixture("no_links.urdf"));
  EXPECT_EQ(none.element(), "robot 'nothing'");
  EXPECT_THAT(none.message(), HasSubstr("no <link>"));

  const auto missing = load_error(fixture("does_not_exist.urdf"));
  EXPECT_EQ(missing.file(), fixture("does_not_exist.urdf").string());
  EXPECT_THAT(missing.message(), HasSubstr("does not exist"));

  const auto tree = load_error(fixture("bad_joint.urdf"));
  EXPECT_EQ(tree.element(), "joint 'to_nowhere' (XML line 4)");
  EXPECT_THAT(tree.message(), HasSubstr("ghost"));
}

TEST(UrdfLoader, NotAUrdf) {
  test::ScratchDir dir;
  const auto file = dir.write("model.sdf", "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"m\"/></sdf>");
  const auto e = load_error(file);
  EXPECT_EQ(e.element(), "<sdf>");
  EXPECT_THAT(e.message(), HasSubstr("not a URDF"));
}

} // namespace
} // namespace hemuro::physics
