#include "cli/commands.hpp"

#include "cli/arguments.hpp"
#include "cli/settings.hpp"

#include "config/limits.hpp"
#include "config/workload.hpp"
#include "input/machine_memory.hpp"
#include "physics/inspect.hpp"
#include "physics/mesh_loader.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/uri_resolver.hpp"
#include "physics/xacro.hpp"
#include "physics/world_cache.hpp"
#include "physics/world_loader.hpp"
#include "report/plan_page.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/work_check.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace hemuro::cli {

namespace {

// "1 shape", "3 shapes".
std::string count(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

} // namespace

int check_scenario_command(const std::string& scenario, const Settings& settings, bool strict, const std::string& plan) {
  const runtime::PreparedRun run = runtime::prepare_run(scenario, parse_settings(settings));
  const auto problems = runtime::check_work(run);
  if (!plan.empty()) {
    report::write_plan_page(plan, run, problems);
    std::printf("plan: %s\n", plan.c_str());
  }
  if (!problems.empty()) {
    for (const auto& p : problems) std::fprintf(stderr, "hemuro: error: %s\n", p.error.what());
    std::fprintf(stderr, "hemuro: %s: %zu problem%s with the work\n", scenario.c_str(), problems.size(),
                 problems.size() == 1 ? "" : "s");
    return 1;
  }
  const auto& s = run.scenario;
  refuse_warnings_if_strict(s, strict);
  std::printf("%s: ok\n", scenario.c_str());
  std::printf("  scenario   %s (seed %llu)\n", s.name.c_str(), static_cast<unsigned long long>(s.seed));
  for (const auto& p : s.parameters) {
    std::string kind{config::to_string(p.decl.type)};
    if (p.decl.type == config::ParameterType::choice) {
      kind.clear();
      for (const auto& o : p.decl.options) kind += (kind.empty() ? "" : "|") + o;
    }
    std::printf("  parameter  %s = %s (%s, default %s%s)%s%s\n", p.decl.name.c_str(), p.value.c_str(), kind.c_str(),
                p.decl.default_value.c_str(), p.in_effect ? "" : "; no effect", p.decl.help.empty() ? "" : ": ",
                p.decl.help.c_str());
  }
  std::printf("  world      %s (%s backend, %s, %s, %s)\n", s.world.kind == "sdf" ? s.world.file.c_str() : "empty plane",
              run.backend.c_str(), count(run.world->shapes.size(), "shape").c_str(),
              count(run.world->triangle_count(), "triangle").c_str(),
              count(run.world->waypoints.size() + s.positions.size(), "named position").c_str());
  for (const auto& [name, model] : run.models) {
    const auto& body = run.bodies.at(name);
    std::printf("  model      %s (%s, %s, radius %.3f m%s)\n", name.c_str(),
                std::string{planning::to_string(model->category)}.c_str(), count(model->tasks.size(), "task").c_str(),
                body.radius,
                body.geometry ? (", URDF " + model->urdf).c_str() : "");
  }
  constexpr std::size_t listed = 20;  // of a large fleet, the first ones and how many more
  for (std::size_t i = 0; i < std::min(listed, s.robots.size()); ++i) {
    const auto& r = s.robots[i];
    std::printf("  robot      %s (%s) at (%.2f, %.2f), battery %.0f %%\n", r.name.c_str(), r.model.c_str(),
                r.start.value.x, r.start.value.y, r.battery);
  }
  if (s.robots.size() > listed) std::printf("  robot      ... and %zu more\n", s.robots.size() - listed);
  for (std::size_t i = 0; i < std::min(listed, s.stations.size()); ++i) {
    const auto& st = s.stations[i];
    std::printf("  station    %s at (%.2f, %.2f), %s\n", st.name.c_str(), st.position.value.x, st.position.value.y,
                count(st.spots.size(), "spot").c_str());
  }
  if (s.stations.size() > listed) std::printf("  station    ... and %zu more\n", s.stations.size() - listed);
  const std::string calls = s.auction.offer_to == 0 ? "calls every robot"
                                                     : "calls the " + std::to_string(s.auction.offer_to) + " best candidates";
  std::printf("  missions   %zu (allocator %s, %s)\n", s.missions.size(), s.auction.allocator.c_str(), calls.c_str());
  const input::MachineMemory machine = input::machine_memory();
  std::printf("  memory     about %s to run (%s); this process may use %s (%s), %s free now\n",
              input::show_bytes(s.memory_estimate).c_str(), s.memory_detail.c_str(),
              machine.limit ? input::show_bytes(static_cast<double>(machine.limit)).c_str() : "what it gets",
              machine.limited_by.empty() ? "no bound known" : machine.limited_by.c_str(),
              input::show_bytes(static_cast<double>(machine.available)).c_str());
  std::printf("  timers     about %.3g events per simulated second at most (the limit is %.3g)\n",
              config::total_rate(config::timer_load(s)), config::limits::max_event_rate);
  if (machine.available && s.memory_estimate > static_cast<double>(machine.available))
    std::printf("  warning    the run may need more memory (%s) than is free now (%s)\n",
                input::show_bytes(s.memory_estimate).c_str(), input::show_bytes(static_cast<double>(machine.available)).c_str());
  for (const auto& w : s.warnings) std::printf("  warning    %s\n", w.what());
  for (const auto& w : run.world->warnings) std::printf("  warning    %s\n", w.c_str());
  for (const auto& [name, body] : run.bodies)
    if (body.geometry)
      for (const auto& w : body.geometry->warnings) std::printf("  warning    %s: %s\n", name.c_str(), w.c_str());
  return 0;
}

int check_model_command(const ModelCheckArgs& args) {
  const auto paths = physics::robot_package_paths(args.urdf, {args.package_paths.begin(), args.package_paths.end()});
  std::map<std::string, std::string> xacro_args;
  for (const auto& text : args.xacro_args) {
    const auto eq = text.find(":=") != std::string::npos ? text.find(":=") : text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--arg '" + text + "': expected NAME:=VALUE (or NAME=VALUE)");
    const std::size_t value_at = eq + (text.compare(eq, 2, ":=") == 0 ? 2 : 1);
    if (!xacro_args.emplace(text.substr(0, eq), text.substr(value_at)).second)
      throw UsageError("--arg '" + text + "': the argument '" + text.substr(0, eq) + "' is given twice");
  }
  if (args.expand) {
    std::fputs(physics::expand_xacro(args.urdf, {xacro_args, paths}).xml.c_str(), stdout);
    return 0;
  }
  physics::MeshLoader meshes;
  const auto robot = physics::load_urdf(args.urdf, paths, meshes, xacro_args);
  std::fputs(physics::describe(*robot).c_str(), stdout);
  return 0;
}

int check_world_command(const std::string& world, const std::vector<std::string>& model_paths,
                        const std::string& waypoints, bool compile) {
  physics::WorldLoadOptions options;
  for (const auto& p : model_paths) options.model_paths.emplace_back(p);
  if (!waypoints.empty()) options.waypoints_file = std::filesystem::path(waypoints);
  if (!compile) {
    std::fputs(physics::describe(*physics::load_world(world, options)).c_str(), stdout);
    return 0;
  }
  const auto folder = physics::world_cache_folder();
  if (!folder) throw std::runtime_error("--compile: the cache is off (HEMURO_CACHE_DIR=off)");
  const auto loaded = physics::load_compiled_world(world, options, *folder);
  std::fputs(physics::describe(loaded.world->world()).c_str(), stdout);
  if (loaded.cache_file.empty()) throw std::runtime_error("--compile: cannot write into " + folder->string());
  std::printf("compiled: %s (%s)\n", loaded.cache_file.c_str(), loaded.from_cache ? "already current" : "written");
  return 0;
}

} // namespace hemuro::cli
