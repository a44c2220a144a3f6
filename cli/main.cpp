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
  run_cmd->add_option("--set", run.settings, "Set a scenario parameter: name=value (repeatable)");
  run_cmd->add_flag("--quiet", run.quiet, "Print only the summary, not the event lines");

  BatchArgs batch;
  auto* batch_cmd = app.add_subcommand("batch", "Run scenarios over a sweep of parameters and seeds, in parallel; "
                                                 "write table.csv, report.html and a folder per run");
  batch_cmd->add_option("SCENARIO", batch.scenarios, "Scenario files (YAML)");
  batch_cmd->add_option("--sweep-file", batch.sweep_file, "Sweep file (YAML): scenarios, their sweeps and seeds");
  batch_cmd->add_option("--sweep", batch.sweeps, "Sweep a parameter: name=v1,v2,... (repeatable)");
  batch_cmd->add_option("--seeds", batch.seeds, "Seeds: 1-5, 1,3,7 (default: each scenario's seed)");
  batch_cmd->add_option("--jobs", batch.jobs, "Runs at once (default: the number of cores)");
  batch_cmd->add_option("--out", batch.out, "Output folder (default: out/batch)");
  batch_cmd->add_flag("--quiet", batch.quiet, "Print only the summary, no progress bar");

  std::string check_file;
  Settings check_settings;
  auto* check_cmd = app.add_subcommand("check", "Validate a scenario (models, URDFs, world, positions) without running it");
  check_cmd->add_option("SCENARIO", check_file, "Scenario file (YAML)")->required();
  check_cmd->add_option("--set", check_settings, "Set a scenario parameter: name=value (repeatable)");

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
    if (*batch_cmd) return batch_command(batch);
    if (*check_cmd) return check_scenario_command(check_file, check_settings);
    if (*model_cmd) return check_model_command(urdf, package_paths);
    if (*world_cmd) return check_world_command(world, model_paths, waypoints);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hemuro: error: %s\n", e.what());
    return 1;
  }
  return 1;
}
