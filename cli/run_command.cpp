#include "cli/commands.hpp"

#include "cli/arguments.hpp"
#include "cli/dashboard_session.hpp"
#include "cli/settings.hpp"
#include "cli/terminal.hpp"
#include "config/scenario_faults.hpp"
#include "history/jsonl.hpp"
#include "report/run_report.hpp"
#include "ros/ros_run.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "web/scene.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace hemuro::cli {

namespace {

void print_summary(const runtime::RunResult& result, const config::Scenario& scenario, const std::filesystem::path& out,
                   bool per_robot) {
  const auto& s = result.summary;
  std::printf("\nScenario %s: seed %llu, allocator %s, %s backend, %s time\n", s.scenario.c_str(),
              static_cast<unsigned long long>(s.seed), s.allocator.c_str(), s.backend.c_str(),
              s.realtime_requested > 0 ? "real" : "virtual");
  if (!scenario.parameters.empty()) std::printf("  parameters      %s\n", parameter_line(scenario.parameters).c_str());
  std::printf("  missions        %zu offered, %zu completed, %zu failed, %zu lost, %zu unfinished (%s)\n",
              s.missions_offered, s.missions_completed, s.missions_failed, s.missions_lost, s.missions_unfinished,
              s.end_reason.c_str());
  std::printf("  reallocations   %llu", static_cast<unsigned long long>(s.reallocations));
  for (const auto& [reason, n] : s.reallocations_by_reason)
    std::printf("  %s %llu", reason.c_str(), static_cast<unsigned long long>(n));
  std::printf("\n  charging        %llu requests, %llu completed\n", static_cast<unsigned long long>(s.charging_requests),
              static_cast<unsigned long long>(s.charging_completed));
  std::printf("  makespan        %.2f s simulated; wall %.3f s; %.0fx real time\n", s.makespan_s, s.wall_s,
              s.realtime_factor);
  if (!s.faults_injected.empty() || s.restarts > 0) {
    std::printf("  faults          ");
    for (const auto& [kind, n] : s.faults_injected) std::printf("%s %llu  ", kind.c_str(), static_cast<unsigned long long>(n));
    std::printf("restarts %llu\n", static_cast<unsigned long long>(s.restarts));
  }
  std::printf("  invariants      %s", s.verdict.ok() ? "all hold" : "VIOLATED");
  for (const auto& v : s.verdict.violations) std::printf("\n    %s at %.2f s: %s", v.invariant.c_str(), v.time, v.detail.c_str());
  std::printf("\n");
  std::printf("  messages        %llu   collisions %llu robot-world, %llu robot-robot\n",
              static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.collisions_robot_world),
              static_cast<unsigned long long>(s.collisions_robot_robot));
  if (per_robot) {
    std::printf("  %-12s %10s %12s\n", "robot", "completed", "distance_m");
    for (const auto& [name, r] : s.robots)
      std::printf("  %-12s %10zu %12.1f\n", name.c_str(), r.missions_completed, r.distance_m);
  }
  if (!out.empty())
    std::printf("Outputs in %s: events.log, missions.csv, summary.json, history.jsonl, report.html, scene.json\n",
                out.string().c_str());
}

// The default output folder, out/<name>: config checks that the name is one safe folder name.
std::filesystem::path default_out(const config::Scenario& s) {
  const std::filesystem::path name = s.name;
  if (name.empty() || name.has_parent_path() || name.is_absolute() || name == "." || name == "..")
    throw std::runtime_error(s.file + ": name: '" + s.name + "' is not a single folder name");
  return std::filesystem::path("out") / name;
}

} // namespace

config::FaultSchedule fault_schedule(const FaultArgs& args, const config::Scenario& scenario) {
  config::FaultSchedule s;
  const auto targets = config::fault_targets(scenario);
  for (const auto& text : args.faults) {
    auto parsed = config::parse_fault(text);
    if (auto* why = std::get_if<std::string>(&parsed)) throw std::invalid_argument("--fault: " + *why);
    const auto& f = std::get<config::FaultSpec>(parsed);
    if (auto why = config::check_target(f, targets)) throw std::invalid_argument("--fault '" + text + "': " + *why);
    s.faults.push_back(f);
  }
  s.link = {args.drop, args.delay, args.duplicate, args.reorder};
  return s;
}

int run_command(const RunArgs& args) {
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  if (args.realtime > max_realtime(run.scenario.control_rate)) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "--realtime: at most %g for this scenario (physics.rate_hz %g): the world is stepped every "
                  "1 / (rate_hz x factor) wall seconds, and below 0.5 ms per step it falls behind the wall clock, "
                  "so motions time out and missions fail",
                  max_realtime(run.scenario.control_rate), run.scenario.control_rate);
    throw UsageError(text);
  }
  const config::FaultSchedule faults = fault_schedule(args.faults, run.scenario);
  const std::filesystem::path out = args.out.empty() ? default_out(run.scenario) : std::filesystem::path(args.out);
  const bool bar = !args.quiet && isatty(STDOUT_FILENO) != 0;
  auto terminal = std::make_shared<Terminal>(stdout, bar, !args.quiet);
  terminal->progress({0.0, run.scenario.max_time, 0, run.scenario.missions.size()});
  runtime::RunOptions options;
  options.seed = args.seed;
  options.out_dir = out;
  options.realtime = args.realtime;
  options.terminal = make_terminal_logger(terminal);
  options.on_progress = [terminal](const runtime::Progress& p) { terminal->progress(p); };
  options.faults = faults;
  options.expires_after = args.expires_after;
  options.log_level = args.log_level == "debug" ? actors::LogLevel::debug
                      : args.log_level == "off" ? actors::LogLevel::off
                                                : actors::LogLevel::info;
  options.drive.pace = args.pace;
  web::Scene scene = web::scene_of(run.scenario, *run.world);
  std::optional<DashboardSession> dashboard;
  if (!args.web.listen.empty()) dashboard.emplace(args.web, scene, options);
  const auto ros_interface = ros_bridge::use_ros_backend(run, options);
  const runtime::RunResult result = runtime::run_scenario(run, options);
  terminal->finish();
  report::write_run_report(out, {run.scenario, result, result.history, *run.world});
  web::write_scene(out / "scene.json", scene);
  print_summary(result, run.scenario, out, !args.quiet);
  if (dashboard) dashboard->linger(args.web.linger);
  const auto& s = result.summary;
  if (s.missions_lost + s.missions_unfinished > 0) return 2;
  return s.verdict.ok() ? 0 : 3;
}

int serve_command(const std::string& out_dir, const WebArgs& web) {
  const std::filesystem::path dir(out_dir);
  if (!std::filesystem::is_directory(dir)) throw std::invalid_argument(out_dir + ": not a folder of a run's outputs");
  web::Scene scene = web::read_scene(dir / "scene.json");
  const history::History history = history::read_jsonl(dir / "history.jsonl");
  DashboardSession dashboard(web, std::move(scene), history);
  std::printf("Replaying %s: %zu events\n", out_dir.c_str(), history.size());
  dashboard.linger(web.linger);
  return 0;
}

} // namespace hemuro::cli
