// hemuro: the command-line entry point.

#include "cli/commands.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <stdexcept>

int main(int argc, char** argv) {
  using namespace hemuro::cli;
  spdlog::set_pattern("%^[%l]%$ %v");
  spdlog::set_level(spdlog::level::warn);

  CLI::App app{"hemuro: heterogeneous multi-robot missions, decomposed, auctioned and run in simulated time"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hemuro 0.1.0");

  RunArgs run;
  std::string realtime;
  auto* run_cmd = app.add_subcommand("run", "Run a scenario and write events.log, missions.csv and summary.json");
  run_cmd->add_option("SCENARIO", run.scenario, "Scenario file (YAML)")->required();
  run_cmd->add_option("--seed", run.seed, "Random seed (default: the scenario's)");
  run_cmd->add_option("--out", run.out, "Output folder (default: out/<scenario name>)");
  auto* realtime_opt =
    run_cmd->add_option("--realtime", realtime, "Run against the wall clock, F simulated seconds per second (default 1)")
      ->expected(0, 1);
  run_cmd->add_flag("--quiet", run.quiet, "Print only the summary, not the event lines");

  std::string check_file;
  auto* check_cmd = app.add_subcommand("check", "Validate a scenario (models, URDFs, world, positions) without running it");
  check_cmd->add_option("SCENARIO", check_file, "Scenario file (YAML)")->required();

  std::string urdf;
  std::vector<std::string> package_paths;
  auto* model_cmd = app.add_subcommand("check-model", "Load a URDF as a simulation would and describe what was built");
  model_cmd->add_option("FILE", urdf, "URDF file")->required();
  model_cmd->add_option("--package-path", package_paths, "Directory searched for package:// URIs (repeatable)");

  std::string world, waypoints;
  std::vector<std::string> model_paths;
  auto* world_cmd = app.add_subcommand("check-world", "Load an SDF world as a simulation would and describe it");
  world_cmd->add_option("FILE", world, "SDF or .world file")->required();
  world_cmd->add_option("--model-path", model_paths, "Directory searched for model:// URIs (repeatable)");
  world_cmd->add_option("--waypoints", waypoints, "Named positions file (default: <world>.waypoints.yaml beside it)");
  bool compile = false;
  world_cmd->add_flag("--compile", compile, "Also compile the world into the cache folder (docs/worlds.md, \"Compiled worlds\")");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (*run_cmd) {
      if (realtime_opt->count() > 0) {
        run.realtime = realtime.empty() ? 1.0 : std::stod(realtime);
        if (!(run.realtime > 0)) throw std::invalid_argument("--realtime needs a factor > 0, got '" + realtime + "'");
      }
      return run_command(run);
    }
    if (*check_cmd) return check_scenario_command(check_file);
    if (*model_cmd) return check_model_command(urdf, package_paths);
    if (*world_cmd) return check_world_command(world, model_paths, waypoints, compile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hemuro: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
