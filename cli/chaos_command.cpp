#include "cli/commands.hpp"
#include "cli/settings.hpp"

#include "runtime/chaos.hpp"
#include "runtime/prepared_run.hpp"

#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace hemuro::cli {

int chaos_command(const ChaosArgs& args) {
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  runtime::ChaosOptions options;
  options.runs = args.runs;
  options.jobs = args.jobs;
  options.seed = args.seed;
  options.schedules.max_faults = args.max_faults;
  // Faults fall within the time the scenario's missions take undisturbed.
  const double makespan = runtime::undisturbed_makespan(run);
  options.schedules.horizon = std::max(10.0, makespan);
  options.expires_after = args.expires_after > 0 ? args.expires_after : 3.0 * makespan + 300.0;
  options.keep_dir = args.out.empty() ? std::filesystem::path("out") / ("chaos-" + run.scenario.name)
                                      : std::filesystem::path(args.out);
  const bool tty = isatty(STDOUT_FILENO) != 0;
  std::mutex mutex;
  if (tty)
    options.on_progress = [&](std::size_t done, std::size_t total) {
      std::lock_guard lock{mutex};
      std::printf("\r\033[K[%zu/%zu] schedules", done, total);
      std::fflush(stdout);
    };
  const runtime::ChaosReport r = runtime::run_chaos(run, options);
  if (tty) std::printf("\r\033[K");

  std::printf("runs %zu\n", r.runs);
  std::printf("wall_s %.2f\n", r.wall_s);
  std::printf("schedules_per_second %.1f\n", r.wall_s > 0 ? static_cast<double>(r.runs) / r.wall_s : 0.0);
  std::printf("missions %zu completed %zu failed %zu\n", r.missions, r.missions_completed, r.missions_failed);
  std::printf("restarts %llu\n", static_cast<unsigned long long>(r.restarts));
  for (const auto& [kind, n] : r.faults_by_kind)
    std::printf("faults_injected %s %llu\n", kind.c_str(), static_cast<unsigned long long>(n));
  for (const auto& [invariant, n] : r.violations_by_invariant)
    std::printf("violations_by_invariant %s %llu\n", invariant.c_str(), static_cast<unsigned long long>(n));
  for (const auto& f : r.failures) {
    std::printf("\nrun %zu broke %zu invariant(s):\n", f.run, f.violations.size());
    for (const auto& v : f.violations) std::printf("  %s at %.2f s: %s\n", v.invariant.c_str(), v.time, v.detail.c_str());
    if (!f.kept.empty()) std::printf("  kept in %s (history.jsonl, events.log, summary.json)\n", f.kept.string().c_str());
    std::printf("  replay: hemuro run %s %s\n", args.scenario.c_str(), f.replay.c_str());
  }
  std::printf("violations %zu\n", r.violations);
  return r.violations == 0 ? 0 : 3;
}

} // namespace hemuro::cli
