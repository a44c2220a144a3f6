#include "runtime/compare.hpp"

#include "optimize/milp_schedule.hpp"
#include "runtime/batch_manifest.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/outputs.hpp"
#include "runtime/schedule_bound.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace hemuro::runtime {
namespace {

double median(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::sort(xs.begin(), xs.end());
  const std::size_t n = xs.size();
  return n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

} // namespace

std::vector<CompareRow> compare_rows(const std::vector<std::string>& allocators, const RecordSource& records,
                                     double bound) {
  struct Figures {
    std::vector<double> spans, energy, idle, messages;
    double redirections = 0.0;
    CompareRow row;
  };
  std::map<std::string, Figures> by_allocator;
  records([&](const RunRecord& r) {
    const auto it = r.settings.find("allocator");
    if (it == r.settings.end()) return;
    auto& f = by_allocator[it->second];
    ++f.row.runs;
    f.row.complete_runs += r.completed == r.missions;
    f.spans.push_back(r.makespan_s);
    if (r.energy_used_pct) f.energy.push_back(*r.energy_used_pct);
    f.idle.push_back(r.idle_share);
    f.messages.push_back(static_cast<double>(r.messages));
    if (auto low = r.reallocations_by_reason.find("low_battery"); low != r.reallocations_by_reason.end())
      f.redirections += static_cast<double>(low->second);
  });
  std::vector<CompareRow> rows;
  for (const auto& allocator : allocators) {
    auto& f = by_allocator[allocator];
    CompareRow row = f.row;
    row.allocator = allocator;
    row.makespan_median = median(f.spans);
    row.makespan_min = f.spans.empty() ? 0.0 : *std::min_element(f.spans.begin(), f.spans.end());
    row.makespan_max = f.spans.empty() ? 0.0 : *std::max_element(f.spans.begin(), f.spans.end());
    row.energy_median = median(f.energy);
    row.idle_share = median(f.idle);
    row.messages_median = median(f.messages);
    row.redirections = row.runs ? f.redirections / static_cast<double>(row.runs) : 0.0;
    row.gap = bound > 0 ? row.makespan_median / bound : 0.0;
    rows.push_back(row);
  }
  return rows;
}

CompareResult compare_allocators(const std::string& scenario_file, const CompareOptions& options) {
  if (options.allocators.empty()) throw std::invalid_argument("compare: name at least one allocator");
  std::vector<BatchRun> plan;
  const std::vector<std::optional<std::uint64_t>> seeds =
    options.seeds.empty() ? std::vector<std::optional<std::uint64_t>>{std::nullopt}
                          : std::vector<std::optional<std::uint64_t>>(options.seeds.begin(), options.seeds.end());
  for (const auto& allocator : options.allocators)
    for (const auto& seed : seeds) {
      BatchRun run{scenario_file, options.settings, seed};
      run.settings["allocator"] = allocator;
      plan.push_back(std::move(run));
    }
  BatchOptions batch_options;
  batch_options.jobs = options.jobs;
  batch_options.out_dir = options.out_dir;
  batch_options.shard = options.shard;
  batch_options.resume = options.resume;
  batch_options.kind = "compare";
  batch_options.allocators = options.allocators;
  batch_options.after_run = options.after_run;
  batch_options.on_progress = options.on_progress;
  CompareResult out;
  out.batch = run_batch(plan, batch_options);
  if (interrupt_requested()) return out;  // interrupted: no baseline, no rows
  if (options.shard && options.shard->index != 0) return out;

  auto settings = plan.front().settings;
  const auto problem = schedule_problem(prepare_run(scenario_file, settings));
  if (options.before_baseline) options.before_baseline(problem.robots.size(), problem.missions.size());
  Baseline baseline;
  baseline.exact = optimize::make_milp_solver()->solve(problem, options.milp_time_limit_s);
  baseline.robots = problem.robots.size();
  baseline.missions = problem.missions.size();
  out.baseline = baseline;
  if (options.shard) {
    write_baseline(shard_dir(options.out_dir, *options.shard), baseline);
    return out;
  }
  out.rows = compare_rows(options.allocators, records_of(out.batch.runs), baseline.bound());
  return out;
}

void write_baseline(const std::filesystem::path& folder, const Baseline& b) {
  const nlohmann::json j = {{"optimal", b.exact.optimal}, {"best_makespan_s", b.exact.best.makespan},
                            {"lower_bound_s", b.exact.lower_bound}, {"robots", b.robots}, {"missions", b.missions}};
  std::filesystem::create_directories(folder);
  write_output(folder / "baseline.json", j.dump(1) + "\n");
}

Baseline read_baseline(const std::filesystem::path& folder) {
  const auto file = folder / "baseline.json";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  try {
    const auto j = nlohmann::json::parse(text.str());
    Baseline b;
    b.exact.optimal = j.at("optimal").get<bool>();
    b.exact.best.makespan = j.at("best_makespan_s").get<double>();
    b.exact.lower_bound = j.at("lower_bound_s").get<double>();
    b.robots = j.at("robots").get<std::size_t>();
    b.missions = j.at("missions").get<std::size_t>();
    return b;
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(file.string() + ": missing or damaged (the compare's first shard writes it once it has "
                             "solved the baseline)");
  }
}

} // namespace hemuro::runtime
