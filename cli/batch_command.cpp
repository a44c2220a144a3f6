#include "cli/commands.hpp"
#include "cli/interrupt.hpp"

#include "cli/terminal.hpp"
#include "config/sweep.hpp"
#include "report/batch_report.hpp"
#include "report/run_report.hpp"
#include "runtime/batch.hpp"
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
  for (const auto& s : args.scenarios) sweep.groups.push_back({s, {}});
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

void print_summary(const runtime::BatchResult& batch, const std::filesystem::path& out) {
  const auto configurations = runtime::batch_configurations(batch);
  std::printf("\nBatch: %zu runs, %zu configurations, %u jobs; %zu world(s) and %zu URDF(s) loaded once\n",
              batch.runs.size(), configurations.size(), batch.jobs, batch.world_loads, batch.urdf_loads);
  std::printf("  wall            %.2f s (%.2f s loading, %.2f s running); %.1f runs per second\n",
              batch.prepare_wall_s + batch.wall_s, batch.prepare_wall_s, batch.wall_s,
              batch.wall_s > 0 ? batch.runs.size() / batch.wall_s : 0.0);
  std::printf("  %-14s %-44s %5s %9s %9s %9s %9s %s\n", "scenario", "parameters", "runs", "min_s", "median_s", "max_s",
              "reference", "missions (completed/failed/lost/unfinished)");
  for (const auto& c : configurations) {
    char reference[32] = "";
    if (c.reference_makespan_s) std::snprintf(reference, sizeof reference, "%.1f", *c.reference_makespan_s);
    std::printf("  %-14s %-44s %5zu %9.1f %9.1f %9.1f %9s %zu/%zu/%zu/%zu of %zu\n", c.scenario.c_str(),
                settings_text(c.settings).c_str(), c.runs.size(), c.makespan_min, c.makespan_median, c.makespan_max,
                reference, c.completed, c.failed, c.lost, c.unfinished, c.missions);
  }
  std::printf("Outputs in %s: table.csv, report.html, runs/\n", out.string().c_str());
}

} // namespace

int batch_command(const BatchArgs& args) {
  stop_on_signals();
  const auto plan = runtime::plan_batch(sweep_of(args));
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / "batch" : std::filesystem::path(args.out);
  std::filesystem::create_directories(out);
  auto terminal = std::make_shared<Terminal>(stdout, !args.quiet && isatty(STDOUT_FILENO) != 0, false);
  runtime::BatchOptions options;
  options.jobs = args.jobs;
  options.out_dir = out;
  options.on_progress = [terminal](const runtime::BatchProgress& p) { terminal->progress(p); };
  options.after_run = [&out](const runtime::BatchRunResult& r) {
    const auto dir = out / r.folder;
    report::write_run_report(dir, {r.prepared->scenario, r.result, r.result.history, *r.prepared->world});
  };
  const auto batch = runtime::run_batch(plan, options);
  terminal->finish();
  runtime::write_csv(out / "table.csv", runtime::batch_table(batch));
  report::write_batch_report(out, batch);
  print_summary(batch, out);
  if (runtime::interrupt_requested()) {
    std::printf("Interrupted: the table holds the %zu runs that ran to their end\n", batch.runs.size());
    return interrupted_exit;
  }
  const bool all_ended = std::all_of(batch.runs.begin(), batch.runs.end(), [](const runtime::BatchRunResult& r) {
    return r.result.summary.missions_lost + r.result.summary.missions_unfinished == 0;
  });
  return all_ended ? 0 : 2;
}

} // namespace hemuro::cli
