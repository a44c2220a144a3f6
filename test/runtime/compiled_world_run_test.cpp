// Runs on compiled worlds: a world read from the cache gives the very outputs of
// one read from source; a robot that cannot start where it is stops the run
// before it starts; a published Gazebo world runs a scenario to completion.

#include "config/config_error.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace hemuro;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const fs::path source = HEMURO_SOURCE_DIR;

class Scratch {
public:
  Scratch() {
    std::random_device rd;
    path_ = fs::temp_directory_path() / ("hemuro_compiled_run_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

// HEMURO_CACHE_DIR for one test.
class CacheDir {
public:
  explicit CacheDir(const std::string& value) {
    if (const char* old = std::getenv("HEMURO_CACHE_DIR")) old_ = old;
    ::setenv("HEMURO_CACHE_DIR", value.c_str(), 1);
  }
  ~CacheDir() {
    if (old_.empty()) ::unsetenv("HEMURO_CACHE_DIR");
    else ::setenv("HEMURO_CACHE_DIR", old_.c_str(), 1);
  }

private:
  std::string old_;
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string without_first_line(const std::string& text) { return text.substr(text.find('\n') + 1); }

runtime::RunResult run_to(const runtime::PreparedRun& prepared, const fs::path& out) {
  runtime::RunOptions options;
  options.out_dir = out;
  return runtime::run_scenario(prepared, options);
}

fs::path write_scenario(const Scratch& dir, const std::string& text) {
  const fs::path file = dir.path() / "scenario.yaml";
  std::ofstream(file) << text;
  return file;
}

} // namespace

TEST(CompiledWorldRun, HospitalFromTheCacheGivesByteIdenticalOutputs) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  const std::string scenario = (source / "scenarios" / "hospital.yaml").string();

  const auto cold = runtime::prepare_run(scenario);
  ASSERT_FALSE(cold.world_from_cache);
  run_to(cold, dir.path() / "cold");
  const auto warm = runtime::prepare_run(scenario);
  ASSERT_TRUE(warm.world_from_cache);
  EXPECT_FALSE(warm.compiled->all_slab_grids().empty()) << "the robots' grids were stored with the world";
  const auto result = run_to(warm, dir.path() / "warm");
  EXPECT_EQ(result.summary.missions_completed, 8u);

  const std::string events = without_first_line(read(dir.path() / "cold" / "events.log"));
  ASSERT_GT(events.size(), 1000u);
  EXPECT_EQ(events, without_first_line(read(dir.path() / "warm" / "events.log")));
  const std::string missions = read(dir.path() / "cold" / "missions.csv");
  ASSERT_FALSE(missions.empty());
  EXPECT_EQ(missions, read(dir.path() / "warm" / "missions.csv"));
}

TEST(CompiledWorldRun, WithTheCacheOffTheWorldIsReadFromSourceEveryTime) {
  CacheDir cache("off");
  const auto run = runtime::prepare_run((source / "scenarios" / "hospital.yaml").string());
  EXPECT_FALSE(run.world_from_cache);
  EXPECT_FALSE(runtime::prepare_run((source / "scenarios" / "hospital.yaml").string()).world_from_cache);
}

std::string hospital_with_robot_at(const std::string& start) {
  return "name: start_check\nworld: {kind: sdf, file: " + (source / "worlds" / "hospital" / "hospital.sdf").string() +
         "}\nmodels: [" + (source / "models" / "rosbot2.yaml").string() + "]\nrobots:\n" +
         "  - {name: Thor, model: rosbot2, start: [4, 7]}\n  - {name: Lost, model: rosbot2, start: " + start +
         "}\nmissions:\n  - {task: inspectPlace, goals: [BigRoom01], deadline: 160, owner: Thor}\n";
}

// What prepare_run (behind `hemuro check` and `run`) says of a scenario with the robot Lost at `start`.
std::string start_error(const std::string& start) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  const fs::path file = write_scenario(dir, hospital_with_robot_at(start));
  try {
    runtime::prepare_run(file.string());
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string() + ":6: robot 'Lost'"));
    return e.what();
  }
  ADD_FAILURE() << "no error for a start at " << start;
  return "";
}

TEST(CompiledWorldRun, ARobotStartingOutsideTheWorldStopsCheckAndRun) {
  EXPECT_THAT(start_error("[40, 7]"), HasSubstr("outside the world"));
}

TEST(CompiledWorldRun, ARobotStartingInsideAWallStopsCheckAndRun) {
  // The hospital's outer wall runs along y = -5.
  const std::string e = start_error("[0, -5]");
  EXPECT_THAT(e, HasSubstr("inside an obstacle"));
  EXPECT_THAT(e, HasSubstr("model 'walls'"));
}

TEST(CompiledWorldRun, APublishedGazeboWorldRunsAScenarioToCompletion) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  const fs::path world = source / "test" / "physics" / "fixtures" / "worlds" / "published" / "published.world";
  const fs::path file = write_scenario(
    dir, "name: published\nworld: {kind: sdf, file: " + world.string() + "}\nmodels: [" +
           (source / "models" / "generic_ugv.yaml").string() +
           "]\nrobots:\n  - {name: R0, model: generic_ugv, start: West}\n  - {name: R1, model: generic_ugv, start: East}\n"
           "missions:\n  - {task: deliverSmallSample, goals: [North, South], deadline: 200, owner: R0}\n"
           "  - {task: inspectPlace, goals: [South], deadline: 200, owner: R0}\n");
  const auto prepared = runtime::prepare_run(file.string());
  EXPECT_EQ(prepared.world->name, "default");
  const auto result = run_to(prepared, {});
  EXPECT_EQ(result.summary.missions_completed, 2u);
  EXPECT_EQ(result.summary.missions_lost, 0u);
  EXPECT_EQ(result.summary.collisions_robot_world, 0u);
}

TEST(CompiledWorldRun, AModelFileMayGivePackagePathsForAUrdfOutsideItsPackage) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  // An ASCII STL triangle in vendor/cube_pkg, a URDF elsewhere that refers to it by package://.
  fs::create_directories(dir.path() / "vendor" / "cube_pkg" / "meshes");
  fs::create_directories(dir.path() / "robots");
  std::ofstream(dir.path() / "vendor" / "cube_pkg" / "meshes" / "body.stl")
    << "solid t\nfacet normal 0 0 1\nouter loop\nvertex -0.2 -0.2 0\nvertex 0.2 -0.2 0\nvertex 0 0.2 0.3\n"
       "endloop\nendfacet\nendsolid t\n";
  std::ofstream(dir.path() / "robots" / "bot.urdf")
    << "<robot name=\"bot\"><link name=\"base\"><collision><geometry><mesh filename=\"package://cube_pkg/meshes/"
       "body.stl\"/></geometry></collision></link></robot>\n";
  std::string model = read(source / "models" / "generic_ugv.yaml");
  const std::string urdf_line = "urdf: urdf/generic_ugv.urdf";
  ASSERT_NE(model.find(urdf_line), std::string::npos);
  model.replace(model.find(urdf_line), urdf_line.size(), "urdf: robots/bot.urdf\npackage_paths: [vendor]");
  std::ofstream(dir.path() / "bot.yaml") << model;
  const fs::path file = write_scenario(
    dir, "name: packages\nworld: {kind: sdf, file: " + (source / "worlds" / "hospital" / "hospital.sdf").string() +
           "}\nmodels: [bot.yaml]\nrobots:\n  - {name: B, model: generic_ugv, start: [4, 7]}\n"
           "missions:\n  - {task: inspectPlace, goals: [BigRoom01], deadline: 160, owner: B}\n");
  const auto prepared = runtime::prepare_run(file.string());
  const auto& body = prepared.bodies.at("generic_ugv");
  ASSERT_TRUE(body.geometry);
  EXPECT_EQ(body.geometry->links.at(0).collisions.size(), 1u);
}

// The box UGV of test/physics/fixtures/robots (1.0 x 0.65 m) in the hospital, sent into Room01, with its model
// file's motion section replaced by `motion` when one is given.
std::string box_ugv_run(const Scratch& dir, const std::string& motion_lines) {
  const fs::path robots = source / "test" / "physics" / "fixtures" / "robots";
  std::string model = read(robots / "box_ugv.yaml");
  model.replace(model.find("urdf: box_ugv.urdf"), 18, "urdf: " + (robots / "box_ugv.urdf").string());
  if (!motion_lines.empty()) model.replace(model.find("  arrival_tolerance: 0.2\n"), 25, "  arrival_tolerance: 0.2\n" + motion_lines);
  std::ofstream(dir.path() / "box_ugv.yaml") << model;
  return "name: box\nworld: {kind: sdf, file: " + (source / "worlds" / "hospital" / "hospital.sdf").string() +
         "}\nmodels: [box_ugv.yaml]\nrobots:\n  - {name: Box, model: box_ugv, start: [4, 7]}\n"
         "missions:\n  - {task: inspectPlace, goals: [Room01], deadline: 300, owner: Box}\n";
}

TEST(CompiledWorldRun, ABoxUgvWithItsUrdfFootprintDrivesIntoAHospitalRoom) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  const auto prepared = runtime::prepare_run(write_scenario(dir, box_ugv_run(dir, "")).string());
  const auto& body = prepared.bodies.at("box_ugv");
  ASSERT_EQ(body.footprint.size(), 4u); // the URDF's box projected to the floor
  EXPECT_NEAR(body.radius, std::hypot(0.5, 0.325), 1e-9);
  const auto result = run_to(prepared, {});
  EXPECT_EQ(result.summary.missions_completed, 1u); // through a 1.2 m door its 0.6 m circle cannot pass
  EXPECT_EQ(result.summary.collisions_robot_world, 0u);
}

TEST(CompiledWorldRun, AModelFilesRadiusOrFootprintWinsOverTheUrdfs) {
  Scratch dir;
  CacheDir cache((dir.path() / "cache").string());
  const auto circle = runtime::prepare_run(write_scenario(dir, box_ugv_run(dir, "  radius: 0.3\n")).string());
  EXPECT_TRUE(circle.bodies.at("box_ugv").footprint.empty());
  EXPECT_DOUBLE_EQ(circle.bodies.at("box_ugv").radius, 0.3); // smaller than the URDF's 0.596 m: as documented
  const auto polygon = runtime::prepare_run(
    write_scenario(dir, box_ugv_run(dir, "  footprint: [[0.4, -0.2], [0.4, 0.2], [-0.4, 0.2], [-0.4, -0.2]]\n")).string());
  ASSERT_EQ(polygon.bodies.at("box_ugv").footprint.size(), 4u);
  EXPECT_NEAR(polygon.bodies.at("box_ugv").radius, std::hypot(0.4, 0.2), 1e-9);
  try {
    runtime::prepare_run(
      write_scenario(dir, box_ugv_run(dir, "  radius: 0.3\n  footprint: [[0.4, -0.2], [0.4, 0.2], [-0.4, 0]]\n")).string());
    ADD_FAILURE() << "radius and footprint together";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("give either radius (a circle) or footprint (a polygon), not both"));
  }
  for (const char* bad : {"[[0, 0], [1, 0]]", "[[0, 0], [1, 0], [2, 0]]", "[[0, 0, 0], [1, 0, 0], [0, 1, 0]]",
                                 "0.5", "[[0, 0], [1, 0], [0, 200]]"})
    EXPECT_THROW(runtime::prepare_run(write_scenario(dir, box_ugv_run(dir, std::string("  footprint: ") + bad + "\n")).string()),
                 config::ConfigError)
      << bad;
}
