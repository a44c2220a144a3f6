#include "runtime/prepared_run.hpp"

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"
#include "physics/load_error.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/world.hpp"
#include "physics/world_cache.hpp"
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
      physics::UriSearchPaths paths;
      paths.package_paths.assign(model.package_paths.begin(), model.package_paths.end());
      for (const fs::path& beside : {urdf.parent_path(), urdf.parent_path().parent_path()}) paths.package_paths.push_back(beside);
      body.geometry = physics::load_urdf(urdf, physics::with_environment(paths).package_paths, meshes);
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

physics::CompiledWorldLoad load_world_compiled(const std::string& file, const physics::WorldLoadOptions& options) {
  if (const auto folder = physics::world_cache_folder()) return physics::load_compiled_world(file, options, *folder);
  return {std::make_shared<physics::CompiledWorld>(physics::load_world(file, options)), false, {}};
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

PreparedRun prepare_run(const std::string& scenario_file) { return prepare_run(config::load_scenario(scenario_file)); }

PreparedRun prepare_run(config::Scenario scenario) {
  PreparedRun run;
  fs::path cache_file; // the world's compiled form, "" when not cached
  auto meshes = std::make_shared<physics::MeshLoader>();
  const auto& w = scenario.world;
  if (w.kind == "sdf") {
    physics::WorldLoadOptions options;
    for (const auto& p : w.model_paths) options.model_paths.emplace_back(p);
    if (!w.waypoints.empty()) options.waypoints_file = fs::path(w.waypoints);
    options.meshes = meshes;
    try {
      auto loaded = load_world_compiled(w.file, options);
      run.compiled = std::move(loaded.world);
      run.world_from_cache = loaded.from_cache;
      cache_file = loaded.cache_file;
    } catch (const physics::LoadError& e) {
      throw config::ConfigError(scenario.file, 0, "world", e.what());
    }
    run.backend = w.backend.empty() ? "bullet" : w.backend;
  } else {
    run.compiled = physics::compile_world(physics::make_empty_world({}));
    run.backend = "kinematic";
  }
  run.world = run.compiled->world_ptr();
  config::resolve_positions(scenario, positions_of(*run.world));
  for (const auto& [name, model] : scenario.models) {
    run.models[name] = std::make_shared<const planning::RobotModel>(model);
    run.bodies[name] = body_of(model, *meshes);
  }
  check_starts(run, scenario, cache_file);
  run.scenario = std::move(scenario);
  return run;
}

} // namespace hemuro::runtime
