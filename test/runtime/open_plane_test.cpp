// A hundred robots crossing an open plane on the Bullet backend: every robot is sent to the point
// opposite its start across the plane's centre, so that all their ways cross there. Give-way between
// moving robots cannot deadlock: no motion ends stuck, so no mission is reallocated as stuck.

#include "config/model_file.hpp"
#include "physics/compiled_world.hpp"
#include "physics/static_world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace hemuro;

namespace {

config::PositionRef at(double x, double y) {
  config::PositionRef r;
  r.value = {x, y, 0.0};
  r.resolved = true;
  return r;
}

// `side` x `side` robots `spacing` apart, each with a mission to its mirror image through the centre.
config::Scenario crossing(int side, double spacing) {
  config::Scenario s;
  s.name = "open_plane_crossing";
  s.file = "open_plane_test";
  s.seed = 7;
  auto model = config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml");
  s.models.emplace(model.name, model);
  const double centre = spacing * (side - 1) / 2.0;
  for (int i = 0; i < side * side; ++i) {
    const double x = spacing * (i % side), y = spacing * (i / side);
    config::RobotSpec r;
    r.name = "R" + std::to_string(i);
    r.model = model.name;
    r.start = at(x, y);
    s.robots.push_back(r);
    config::MissionSpec m;
    m.id = "M" + std::to_string(i);
    m.task = "inspectPlace";
    m.goals = {at(2 * centre - x, 2 * centre - y)};
    m.deadline = 600.0;
    m.owner = r.name;
    m.assign = r.name; // given to it: it crosses, whoever is nearer
    s.missions.push_back(m);
  }
  s.noise = {0.0, 0.0};
  s.max_time = 2000.0;
  return s;
}

TEST(OpenPlane, AHundredRobotsCrossingOnTheBulletBackendReportNoStuckReallocation) {
  auto prepared = runtime::prepare_run(crossing(10, 2.5));
  prepared.compiled = physics::compile_world(physics::make_empty_world({}));
  prepared.world = prepared.compiled->world_ptr();
  prepared.backend = "bullet";
  runtime::RunOptions options;
  options.log_level = actors::LogLevel::off;
  const auto result = runtime::run_scenario(prepared, options);
  const auto& summary = result.summary;
  EXPECT_EQ(summary.missions_completed, 100u) << summary.end_reason;
  const auto stuck = summary.reallocations_by_reason.find("stuck");
  EXPECT_EQ(stuck == summary.reallocations_by_reason.end() ? 0u : stuck->second, 0u);
  EXPECT_EQ(summary.collisions_robot_robot, 0u);
}

} // namespace
