#include "runtime/prepared_run.hpp"

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world_loader.hpp"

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

physics::BodySpec body_of(const planning::RobotModel& model, physics::MeshLoader& meshes) {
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
  if (!model.urdf.empty()) {
    try {
      const fs::path urdf = model.urdf;
      body.geometry = physics::load_urdf(urdf, {urdf.parent_path(), urdf.parent_path().parent_path()}, meshes);
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(model.source_file, 0, "urdf", e.what());
    }
    if (model.motion.radius <= 0 && body.geometry->footprint_radius > 0) body.radius = body.geometry->footprint_radius;
    if (model.motion.height <= 0 && !body.geometry->extent.isEmpty())
      body.height = std::max(0.05, body.geometry->extent.max().z());
  }
  return body;
}

std::map<std::string, planning::Position> positions_of(const physics::StaticWorld& world) {
  std::map<std::string, planning::Position> out;
  for (const auto& [name, p] : world.waypoints) out[name] = {p.x(), p.y(), p.z()};
  return out;
}

} // namespace

PreparedRun prepare_run(const std::string& scenario_file) { return prepare_run(config::load_scenario(scenario_file)); }

PreparedRun prepare_run(config::Scenario scenario) {
  PreparedRun run;
  auto meshes = std::make_shared<physics::MeshLoader>();
  const auto& w = scenario.world;
  if (w.kind == "sdf") {
    physics::WorldLoadOptions options;
    for (const auto& p : w.model_paths) options.model_paths.emplace_back(p);
    if (!w.waypoints.empty()) options.waypoints_file = fs::path(w.waypoints);
    options.meshes = meshes;
    try {
      run.world = physics::load_world(w.file, options);
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(scenario.file, 0, "world", e.what());
    }
    run.backend = w.backend.empty() ? "bullet" : w.backend;
  } else {
    run.world = physics::make_empty_world({});
    run.backend = "kinematic";
  }
  config::resolve_positions(scenario, positions_of(*run.world));
  for (const auto& [name, model] : scenario.models) {
    run.models[name] = std::make_shared<const planning::RobotModel>(model);
    run.bodies[name] = body_of(model, *meshes);
  }
  run.scenario = std::move(scenario);
  return run;
}

} // namespace hemuro::runtime
