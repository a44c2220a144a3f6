#include "cli/commands.hpp"
#include "cli/interrupt.hpp"

#include "cli/settings.hpp"
#include "cli/sweep_commands.hpp"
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

void print_comparison(const report::Comparison& comparison, const std::filesystem::path& out) {
  const auto& b = comparison.baseline;
  std::printf("Exact baseline (MILP, %zu robots x %zu missions; approaches from each robot's start or previous "
              "mission, charging the drain forces): ",
              b.robots, b.missions);
  if (b.exact.optimal) std::printf("optimum %.1f s\n", b.exact.best.makespan);
  else std::printf("best %.1f s, proven lower bound %.1f s (time limit)\n", b.exact.best.makespan, b.exact.lower_bound);
  std::printf("%-14s %5s %9s %9s %9s %10s %7s %13s %10s %9s\n", "allocator", "runs", "min_s", "median_s", "max_s",
              "energy_%", "idle", "redirections", "messages", "gap");
  for (const auto& r : comparison.rows)
    std::printf("%-14s %2zu/%-2zu %9.1f %9.1f %9.1f %10.1f %6.0f%% %13.1f %10.0f %8.2fx\n", r.allocator.c_str(),
                r.complete_runs, r.runs, r.makespan_min, r.makespan_median, r.makespan_max, r.energy_median,
                100.0 * r.idle_share, r.redirections, r.messages_median, r.gap);
  std::printf("runs: complete/all; gap: median makespan / %s; report.html, compare.md, table.csv and runs/ in %s\n",
              b.exact.optimal ? "the optimum" : "the lower bound", out.string().c_str());
}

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
  options.resume = args.shards.resume;
  if (!args.shards.shard.empty()) options.shard = runtime::parse_shard(args.shards.shard);
  std::filesystem::create_directories(options.out_dir);
  options.after_run = [&options](const runtime::BatchRunResult& r) {
    report::write_run_report(options.out_dir / r.folder, {r.prepared->scenario, r.result, r.result.history, *r.prepared->world});
  };
  options.before_baseline = [&options](std::size_t robots, std::size_t missions) {
    std::printf("Solving the exact baseline: the MILP of %zu robots x %zu missions, for at most %.0f s ...\n", robots,
                missions, options.milp_time_limit_s);
    std::fflush(stdout);
  };
  const auto result = runtime::compare_allocators(args.scenario, options);
  if (options.shard) {
    std::printf("Shard %s of the comparison: %zu runs (%zu made, %zu complete already)%s\n",
                runtime::shard_text(*options.shard).c_str(), result.batch.runs.size(), result.batch.made,
                result.batch.resumed, result.baseline ? ", and the exact baseline" : "");
    if (runtime::interrupt_requested()) {
      std::printf("Interrupted: the shard holds the runs that ran to their end; --resume makes the rest\n");
      return interrupted_exit;
    }
    std::printf("When every shard has ended: hemuro batch --merge %s [the other shards' folders]\n",
                options.out_dir.string().c_str());
    return 0;
  }
  const auto records = runtime::records_of(result.batch.runs);
  runtime::write_table_csv(options.out_dir / "table.csv", records);
  if (runtime::interrupt_requested()) {  // no baseline, no comparison: the table of the runs that ended
    std::printf("Interrupted: table.csv in %s holds the %zu runs that ran to their end\n",
                options.out_dir.string().c_str(), result.batch.runs.size());
    return interrupted_exit;
  }
  const report::Comparison comparison{result.rows, *result.baseline};
  report::write_compare_report(options.out_dir, comparison, report::facts_of(result.batch), records);
  print_comparison(comparison, options.out_dir);
  return 0;
}

} // namespace hemuro::cli
