#include "runtime/prepared_run.hpp"

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"
#include "physics/load_error.hpp"
#include "physics/world.hpp"
#include "physics/world_cache.hpp"
#include "runtime/asset_cache.hpp"

#include <filesystem>

namespace hemuro::runtime {

namespace fs = std::filesystem;

namespace {

physics::DriveKind drive_kind(const std::string& d) {
  if (d == "differential") return physics::DriveKind::differential;
  if (d == "skid_steer") return physics::DriveKind::skid_steer;
  if (d == "quadrotor") return physics::DriveKind::quadrotor;
  return physics::DriveKind::unicycle;
}

physics::BodySpec body_of(const planning::RobotModel& model, AssetCache& assets) {
  physics::BodySpec body;
  body.model = model.name;
  body.drive = drive_kind(model.motion.drive);
  body.limits.max_speed = model.motion.max_speed;
  body.limits.max_accel = model.motion.max_accel;
  body.limits.max_yaw_rate = model.motion.max_yaw_rate;
  body.limits.arrival_tolerance = model.motion.arrival_tolerance;
  body.limits.climb_rate = model.motion.climb_rate;
  body.limits.cruise_altitude = model.motion.cruise_altitude;
  body.height = model.motion.height > 0 ? model.motion.height : 0.3;
  body.radius = model.motion.radius > 0 ? model.motion.radius : 0.25;
  // The footprint the planner keeps off the geometry: the model file's polygon, else its radius, else the
  // URDF's collision shapes projected to the floor (the model file's word wins over the URDF's).
  for (const auto& [x, y] : model.motion.footprint) body.footprint.emplace_back(x, y);
  if (!model.urdf.empty()) {
    try {
      body.geometry = assets.urdf(model.urdf, model.package_paths, model.urdf_args);
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(model.source_file, 0, "urdf", e.what());
    }
    const bool from_urdf = model.motion.radius <= 0 && model.motion.footprint.empty();
    if (from_urdf && body.geometry->footprint_radius > 0) body.radius = body.geometry->footprint_radius;
    if (from_urdf) body.footprint = body.geometry->footprint;
    if (model.motion.height <= 0 && !body.geometry->extent.isEmpty())
      body.height = std::max(0.05, body.geometry->extent.max().z());
  }
  if (!model.motion.footprint.empty()) {
    body.radius = 0.0; // the polygon's farthest corner
    for (const auto& corner : body.footprint) body.radius = std::max(body.radius, corner.norm());
  }
  return body;
}

std::map<std::string, planning::Position> positions_of(const physics::StaticWorld& world) {
  std::map<std::string, planning::Position> out;
  for (const auto& [name, p] : world.waypoints) out[name] = {p.x(), p.y(), p.z()};
  return out;
}

// Where the prepared run meets its world: a robot that cannot start where it is would never bid.
// The maps built on the way are kept in the compiled world, and stored with it.
void check_starts(const PreparedRun& run, const config::Scenario& scenario, const fs::path& cache_file) {
  if (run.backend != "bullet") return;
  const auto grids_before = run.compiled->all_map_specs().size();
  for (const auto& r : scenario.robots) {
    physics::Pose start;
    start.position = {r.start.value.x, r.start.value.y, r.start.value.z};
    start.yaw = r.yaw;
    std::string problem;
    try {
      problem = physics::start_problem(run.compiled, run.bodies.at(r.model), start);
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(scenario.file, 0, "world", e.what());
    }
    if (!problem.empty())
      throw config::ConfigError(scenario.file, r.start.line, "robot '" + r.name + "'", problem);
  }
  if (!cache_file.empty() && run.compiled->all_map_specs().size() > grids_before)
    physics::store_compiled_world(*run.compiled, cache_file);
}

} // namespace

PreparedRun prepare_run(const std::string& scenario_file, const config::ParameterSettings& settings) {
  return prepare_run(config::load_scenario(scenario_file, settings));
}

PreparedRun prepare_run(config::Scenario scenario) {
  AssetCache assets;
  return prepare_run(std::move(scenario), assets);
}

PreparedRun prepare_run(config::Scenario scenario, AssetCache& assets) {
  PreparedRun run;
  fs::path cache_file; // the world's compiled form, "" when not cached
  const auto& w = scenario.world;
  if (w.kind == "sdf") {
    try {
      const auto loaded = assets.world(w);
      run.compiled = loaded.world;
      run.world_from_cache = loaded.from_cache;
      cache_file = loaded.cache_file;
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(scenario.file, 0, "world", e.what());
    }
    run.backend = w.backend.empty() ? "bullet" : w.backend;
  } else {
    run.compiled = physics::compile_world(physics::make_empty_world({}));
    run.backend = w.backend == "ros" ? "ros" : "kinematic";
  }
  run.world = run.compiled->world_ptr();
  config::resolve_positions(scenario, positions_of(*run.world));
  for (const auto& [name, model] : scenario.models) {
    run.models[name] = std::make_shared<const planning::RobotModel>(model);
    run.bodies[name] = body_of(model, assets);
  }
  check_starts(run, scenario, cache_file);
  run.scenario = std::move(scenario);
  return run;
}

} // namespace hemuro::runtime
