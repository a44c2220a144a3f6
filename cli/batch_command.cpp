#include "cli/commands.hpp"
#include "cli/interrupt.hpp"

#include "cli/sweep_commands.hpp"
#include "cli/terminal.hpp"
#include "config/sweep.hpp"
#include "report/batch_report.hpp"
#include "report/run_report.hpp"
#include "runtime/batch.hpp"
#include "runtime/batch_manifest.hpp"
#include "runtime/batch_table.hpp"
#include "runtime/interrupt.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hemuro::cli {

namespace {

config::Sweep sweep_of(const BatchArgs& args) {
  config::Sweep sweep;
  if (!args.sweep_file.empty()) sweep = config::load_sweep_file(args.sweep_file);
  for (const auto& s : args.scenarios) sweep.groups.push_back({s, {}, {}});
  if (sweep.groups.empty()) throw std::invalid_argument("batch: give scenario files or --sweep-file");
  for (const auto& text : args.sweeps) {
    auto axis = config::parse_sweep_axis(text);
    // The command line's values for a parameter replace the sweep file's.
    for (auto& g : sweep.groups) std::erase_if(g.axes, [&](const config::SweepAxis& a) { return a.name == axis.name; });
    std::erase_if(sweep.axes, [&](const config::SweepAxis& a) { return a.name == axis.name; });
    for (const auto& a : sweep.axes)
      if (a.name == axis.name) throw std::invalid_argument("--sweep " + text + ": '" + axis.name + "' is swept twice");
    sweep.axes.push_back(std::move(axis));
  }
  if (!args.seeds.empty()) sweep.seeds = config::parse_seeds(args.seeds);
  return sweep;
}

std::string settings_text(const config::ParameterSettings& settings) {
  std::string out;
  for (const auto& [k, v] : settings) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out.empty() ? "(defaults)" : out;
}

void check_modes(const BatchArgs& args) {
  const bool shard = !args.shards.shard.empty();
  if (!args.merge.empty() && (shard || args.shards.resume || args.slurm.submit || !args.scenarios.empty() ||
                              !args.sweep_file.empty() || !args.out.empty()))
    throw std::invalid_argument("--merge OUT [DIR...] takes no sweep, --out, --shard, --resume or --slurm: it merges what "
                                "the DIRs hold into OUT");
  if (args.slurm.submit && shard)
    throw std::invalid_argument("--slurm gives every array task its shard: leave out --shard (--shards N sets how many)");
  if (!args.slurm.submit && (!args.slurm.partition.empty() || !args.slurm.time.empty() || args.slurm.wait))
    throw std::invalid_argument("--partition, --time and --wait go with --slurm");
}

} // namespace

int print_batch_summary(const report::BatchFacts& facts, const std::vector<runtime::BatchConfiguration>& configurations,
                        const std::filesystem::path& out) {
  std::printf("\nBatch: %zu runs, %zu configurations, %u jobs", facts.runs, configurations.size(), facts.jobs);
  if (facts.shards > 1) std::printf(" in each of %zu shards", facts.shards);
  std::printf("; %zu world(s) and %zu URDF(s) loaded once%s\n", facts.world_loads, facts.urdf_loads,
              facts.shards > 1 ? " per shard" : "");
  if (facts.resumed > 0) std::printf("  resumed         %zu runs complete already, %zu made\n", facts.resumed, facts.made);
  std::printf("  wall            %.2f s (%.2f s loading, %.2f s running)", facts.prepare_wall_s + facts.wall_s,
              facts.prepare_wall_s, facts.wall_s);
  if (facts.shards > 1) std::printf(" in the longest shard\n");
  else std::printf("; %.1f runs per second\n", facts.wall_s > 0 ? static_cast<double>(facts.made) / facts.wall_s : 0.0);
  std::printf("  %-14s %-44s %5s %9s %9s %9s %9s %s\n", "scenario", "parameters", "runs", "min_s", "median_s", "max_s",
              "reference", "missions (completed/failed/lost/unfinished)");
  bool all_ended = true;
  for (const auto& c : configurations) {
    char reference[32] = "";
    if (c.reference_makespan_s) std::snprintf(reference, sizeof reference, "%.1f", *c.reference_makespan_s);
    std::printf("  %-14s %-44s %5zu %9.1f %9.1f %9.1f %9s %zu/%zu/%zu/%zu of %zu\n", c.scenario.c_str(),
                settings_text(c.settings).c_str(), c.runs.size(), c.makespan_min, c.makespan_median, c.makespan_max,
                reference, c.completed, c.failed, c.lost, c.unfinished, c.missions);
    all_ended = all_ended && c.lost + c.unfinished == 0;
  }
  std::printf("Outputs in %s: table.csv, report.html, runs.html, runs/\n", out.string().c_str());
  return all_ended ? 0 : 2;
}

int batch_command(const BatchArgs& args) {
  check_modes(args);
  if (!args.merge.empty()) {
    std::vector<std::filesystem::path> dirs(args.merge.begin() + 1, args.merge.end());
    if (dirs.empty()) dirs.emplace_back(args.merge.front());
    return merge_batch(args.merge.front(), dirs);
  }
  const auto plan = runtime::plan_batch(sweep_of(args));
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / "batch" : std::filesystem::path(args.out);
  if (args.slurm.submit) return run_on_slurm(args, plan, out);
  stop_on_signals();  // a Slurm task's shard too: scancel's SIGTERM stops it as an interrupt
  std::filesystem::create_directories(out);
  auto terminal = std::make_shared<Terminal>(stdout, !args.quiet && isatty(STDOUT_FILENO) != 0, false);
  runtime::BatchOptions options;
  options.jobs = args.jobs;
  options.out_dir = out;
  options.resume = args.shards.resume;
  if (!args.shards.shard.empty()) options.shard = runtime::parse_shard(args.shards.shard);
  options.on_progress = [terminal](const runtime::BatchProgress& p) { terminal->progress(p); };
  options.after_run = [&out](const runtime::BatchRunResult& r) {
    report::write_run_report(out / r.folder, {r.prepared->scenario, r.result, r.result.history, *r.prepared->world});
  };
  const auto batch = runtime::run_batch(plan, options);
  terminal->finish();
  const auto records = runtime::records_of(batch.runs);
  if (options.shard) {
    const auto dir = runtime::shard_dir(out, *options.shard);
    std::printf("Shard %s: %zu of the sweep's %zu runs (%zu made, %zu complete already) in %.2f s; its table: %s\n",
                runtime::shard_text(*options.shard).c_str(), batch.runs.size(), batch.planned, batch.made, batch.resumed,
                batch.prepare_wall_s + batch.wall_s, (dir / "table.csv").string().c_str());
    if (runtime::interrupt_requested()) {
      std::printf("Interrupted: the shard's table holds the %zu runs that ran to their end; --resume makes the rest\n",
                  batch.runs.size());
      return interrupted_exit;
    }
    std::printf("When every shard has ended: hemuro batch --merge %s [the other shards' folders]\n", out.string().c_str());
    return std::all_of(batch.runs.begin(), batch.runs.end(), [](const runtime::RunRecord& r) {
             return r.lost + r.unfinished == 0;
           }) ? 0 : 2;
  }
  runtime::write_table_csv(out / "table.csv", records);
  const auto facts = report::facts_of(batch);
  const auto configurations = report::write_batch_report(out, facts, records);
  const int code = print_batch_summary(facts, configurations, out);
  if (runtime::interrupt_requested()) {
    std::printf("Interrupted: the table holds the %zu runs that ran to their end\n", batch.runs.size());
    return interrupted_exit;
  }
  return code;
}

} // namespace hemuro::cli
