#include "cli/commands.hpp"
#include "cli/interrupt.hpp"

#include "cli/settings.hpp"
#include "config/sweep.hpp"
#include "report/compare_report.hpp"
#include "report/run_report.hpp"
#include "runtime/batch_table.hpp"
#include "runtime/compare.hpp"
#include "runtime/interrupt.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace hemuro::cli {

int compare_command(const CompareArgs& args) {
  stop_on_signals();
  runtime::CompareOptions options;
  std::stringstream names(args.allocators);
  for (std::string name; std::getline(names, name, ',');)
    if (!name.empty()) options.allocators.push_back(name);
  if (!args.seeds.empty()) options.seeds = config::parse_seeds(args.seeds);
  options.settings = parse_settings(args.settings);
  options.jobs = args.jobs;
  options.out_dir = args.out.empty() ? std::filesystem::path("out") / "compare" : std::filesystem::path(args.out);
  options.milp_time_limit_s = args.milp_time_limit;
  std::filesystem::create_directories(options.out_dir);
  options.after_run = [&options](const runtime::BatchRunResult& r) {
    report::write_run_report(options.out_dir / r.folder, {r.prepared->scenario, r.result, r.result.history, *r.prepared->world});
  };
  const auto result = runtime::compare_allocators(args.scenario, options);
  runtime::write_csv(options.out_dir / "table.csv", runtime::batch_table(result.batch));
  if (runtime::interrupt_requested()) {  // no baseline, no comparison: the table of the runs that ended
    std::printf("Interrupted: table.csv in %s holds the %zu runs that ran to their end\n",
                options.out_dir.string().c_str(), result.batch.runs.size());
    return interrupted_exit;
  }
  report::write_compare_report(options.out_dir, result);
  const auto& exact = result.exact;
  std::printf("Exact baseline (MILP, %zu robots x %zu missions; approaches from each robot's start or previous "
              "mission, charging the drain forces): ",
              result.batch.runs.front().prepared->scenario.robots.size(),
              result.batch.runs.front().prepared->scenario.missions.size());
  if (exact.optimal) std::printf("optimum %.1f s\n", exact.best.makespan);
  else std::printf("best %.1f s, proven lower bound %.1f s (time limit)\n", exact.best.makespan, exact.lower_bound);
  std::printf("%-14s %5s %9s %9s %9s %10s %7s %13s %10s %9s\n", "allocator", "runs", "min_s", "median_s", "max_s",
              "energy_%", "idle", "redirections", "messages", "gap");
  for (const auto& r : result.rows)
    std::printf("%-14s %2zu/%-2zu %9.1f %9.1f %9.1f %10.1f %6.0f%% %13.1f %10.0f %8.2fx\n", r.allocator.c_str(),
                r.complete_runs, r.runs, r.makespan_min, r.makespan_median, r.makespan_max, r.energy_median,
                100.0 * r.idle_share, r.redirections, r.messages_median, r.gap);
  std::printf("runs: complete/all; gap: median makespan / %s; report.html, compare.md, table.csv and runs/ in %s\n",
              exact.optimal ? "the optimum" : "the lower bound", options.out_dir.string().c_str());
  return 0;
}

} // namespace hemuro::cli
