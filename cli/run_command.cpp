#include "cli/commands.hpp"

#include "cli/settings.hpp"
#include "cli/terminal.hpp"
#include "report/run_report.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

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
  std::printf("  messages        %llu   collisions %llu robot-world, %llu robot-robot\n",
              static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.collisions_robot_world),
              static_cast<unsigned long long>(s.collisions_robot_robot));
  if (per_robot) {
    std::printf("  %-12s %10s %12s\n", "robot", "completed", "distance_m");
    for (const auto& [name, r] : s.robots)
      std::printf("  %-12s %10zu %12.1f\n", name.c_str(), r.missions_completed, r.distance_m);
  }
  if (!out.empty()) std::printf("Outputs in %s: events.log, missions.csv, summary.json, report.html\n", out.string().c_str());
}

} // namespace

int run_command(const RunArgs& args) {
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / run.scenario.name : std::filesystem::path(args.out);
  auto terminal = std::make_shared<Terminal>(stdout, isatty(STDOUT_FILENO) != 0, !args.quiet);
  runtime::RunOptions options;
  options.seed = args.seed;
  options.out_dir = out;
  options.realtime = args.realtime;
  options.terminal = make_terminal_logger(terminal);
  options.on_progress = [terminal](const runtime::Progress& p) { terminal->progress(p); };
  const runtime::RunResult result = runtime::run_scenario(run, options);
  terminal->finish();
  report::write_run_report(out, {run.scenario, result, report::history_in(out), *run.world});
  print_summary(result, run.scenario, out, !args.quiet);
  const auto& s = result.summary;
  return s.missions_lost + s.missions_unfinished > 0 ? 2 : 0;
}

} // namespace hemuro::cli
