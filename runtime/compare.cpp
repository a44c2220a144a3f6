#include "runtime/compare.hpp"

#include "optimize/milp_schedule.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/schedule_bound.hpp"

#include <algorithm>
#include <stdexcept>

namespace hemuro::runtime {
namespace {

double median(std::vector<double> xs) {
  if (xs.empty()) return 0.0;
  std::sort(xs.begin(), xs.end());
  const std::size_t n = xs.size();
  return n % 2 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

// The share of the fleet's time up to the makespan that no robot spent executing a mission.
double idle_share(const RunResult& r, std::size_t robots) {
  const double span = r.summary.makespan_s;
  if (span <= 0 || robots == 0) return 0.0;
  double busy = 0.0;
  for (const auto& m : r.missions)
    if (m.actual > 0) busy += m.actual;
  return std::clamp(1.0 - busy / (span * static_cast<double>(robots)), 0.0, 1.0);
}

} // namespace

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
  batch_options.after_run = options.after_run;
  CompareResult out;
  out.batch = run_batch(plan, batch_options);
  if (out.batch.runs.empty() || interrupt_requested()) return out;  // interrupted: no baseline, no rows
  const auto problem = schedule_problem(*out.batch.runs.front().prepared);
  out.exact = optimize::make_milp_solver()->solve(problem, options.milp_time_limit_s);
  const double bound = out.exact.optimal ? out.exact.best.makespan : out.exact.lower_bound;
  for (const auto& allocator : options.allocators) {
    CompareRow row;
    row.allocator = allocator;
    std::vector<double> spans, energy, idle, messages;
    double redirections = 0.0;
    for (const auto& r : out.batch.runs) {
      if (r.run.settings.at("allocator") != allocator) continue;
      const auto& s = r.result.summary;
      ++row.runs;
      row.complete_runs += s.missions_completed == s.missions_declared;
      spans.push_back(s.makespan_s);
      if (r.energy_used_pct) energy.push_back(*r.energy_used_pct);
      idle.push_back(idle_share(r.result, r.prepared->scenario.robots.size()));
      messages.push_back(static_cast<double>(s.messages));
      if (auto it = s.reallocations_by_reason.find("low_battery"); it != s.reallocations_by_reason.end())
        redirections += static_cast<double>(it->second);
    }
    row.makespan_median = median(spans);
    row.makespan_min = spans.empty() ? 0.0 : *std::min_element(spans.begin(), spans.end());
    row.makespan_max = spans.empty() ? 0.0 : *std::max_element(spans.begin(), spans.end());
    row.energy_median = median(energy);
    row.idle_share = median(idle);
    row.messages_median = median(messages);
    row.redirections = row.runs ? redirections / static_cast<double>(row.runs) : 0.0;
    row.gap = bound > 0 ? row.makespan_median / bound : 0.0;
    out.rows.push_back(row);
  }
  return out;
}

} // namespace hemuro::runtime
