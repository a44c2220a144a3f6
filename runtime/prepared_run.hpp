#pragma once
// Everything a run needs, loaded and checked once: the scenario, its robot
// models, the compiled world and the robots' bodies. `hemuro check` stops here;
// `hemuro run`, batches, chaos campaigns and the benchmarks go on to run it,
// any number of times, from any number of threads.

#include "config/scenario.hpp"
#include "physics/body.hpp"
#include "physics/compiled_world.hpp"
#include "physics/static_world.hpp"

#include <map>
#include <memory>
#include <string>

namespace hemuro::runtime {

struct PreparedRun {
  config::Scenario scenario;                                                // positions resolved
  std::shared_ptr<const physics::StaticWorld> world;                        // = compiled->world_ptr()
  std::shared_ptr<const physics::CompiledWorld> compiled;                   // the world with its grids and scene, shared by the runs
  bool world_from_cache = false;                                            // read from a compiled world (world_cache.hpp)
  std::string backend;                                                      // "kinematic", "bullet" or "ros"
  std::map<std::string, std::shared_ptr<const planning::RobotModel>> models; // by model name
  std::map<std::string, physics::BodySpec> bodies;                          // by model name
};

// Loads and checks `scenario_file` with its parameters set by `settings`, its model
// files, URDFs and world (through the compiled-world cache unless HEMURO_CACHE_DIR=off),
// and that every robot can start where it is. Throws config::ConfigError naming the
// file (the scenario, a model file) and the entry.
PreparedRun prepare_run(const std::string& scenario_file, const config::ParameterSettings& settings = {});

// The same for a scenario already parsed (benchmarks build scenarios in code).
PreparedRun prepare_run(config::Scenario scenario);

class AssetCache;
// The same, taking the world and the robots' URDFs from `assets` (loaded there on first use).
PreparedRun prepare_run(config::Scenario scenario, AssetCache& assets);

} // namespace hemuro::runtime
