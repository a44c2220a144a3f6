#include "runtime/batch.hpp"

#include "config/scenario_file.hpp"
#include "history/figures.hpp"
#include "runtime/asset_cache.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/parallel.hpp"

#include <chrono>
#include <exception>
#include <mutex>

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

double seconds_since(wall_clock::time_point start) {
  return std::chrono::duration<double>(wall_clock::now() - start).count();
}

// Every combination of the axes' values, the first axis varying slowest.
std::vector<config::ParameterSettings> combinations(const std::vector<config::SweepAxis>& axes) {
  std::vector<config::ParameterSettings> out{{}};
  for (const auto& axis : axes) {
    std::vector<config::ParameterSettings> next;
    for (const auto& partial : out)
      for (const auto& value : axis.values) {
        auto s = partial;
        s[axis.name] = value;
        next.push_back(std::move(s));
      }
    out = std::move(next);
  }
  return out;
}

std::string safe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
                    c == '_' || c == '=';
    out += ok ? c : '_';
  }
  return out;
}

} // namespace

std::vector<BatchRun> plan_batch(const config::Sweep& sweep) {
  std::vector<BatchRun> plan;
  for (const auto& group : sweep.groups) {
    auto axes = group.axes;
    for (const auto& common : sweep.axes) {
      bool own = false;
      for (const auto& a : group.axes) own = own || a.name == common.name;
      if (!own) axes.push_back(common);
    }
    for (const auto& settings : combinations(axes)) {
      if (sweep.seeds.empty()) plan.push_back({group.scenario, settings, std::nullopt});
      for (const auto seed : sweep.seeds) plan.push_back({group.scenario, settings, seed});
    }
  }
  return plan;
}

std::filesystem::path run_folder(std::size_t index, std::size_t total, const std::string& scenario,
                                 const config::ParameterSettings& settings, std::uint64_t seed) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total).size());
  std::string n = std::to_string(index + 1);
  std::string name = std::string(width - std::min(width, n.size()), '0') + n + "_" + safe(scenario);
  for (const auto& [key, value] : settings) name += "_" + safe(key) + "=" + safe(value);
  name += "_seed=" + std::to_string(seed);
  return std::filesystem::path("runs") / name;
}

BatchResult run_batch(const std::vector<BatchRun>& plan, const BatchOptions& options) {
  BatchResult batch;
  batch.jobs = options.jobs ? options.jobs : default_jobs();
  const auto prepare_start = wall_clock::now();
  AssetCache assets;
  batch.runs.resize(plan.size());
  std::vector<std::exception_ptr> errors(plan.size());
  for_each_parallel(plan.size(), batch.jobs, [&](std::size_t i) {
    try {
      BatchRunResult& r = batch.runs[i];
      r.index = i;
      r.run = plan[i];
      r.prepared = std::make_shared<const PreparedRun>(
        prepare_run(config::load_scenario(plan[i].scenario_file, plan[i].settings), assets));
      r.seed = plan[i].seed.value_or(r.prepared->scenario.seed);
      r.folder = run_folder(i, plan.size(), r.prepared->scenario.name, plan[i].settings, r.seed);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  // The first run's error in plan order, whichever thread met it first.
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  batch.world_loads = assets.world_loads();
  batch.urdf_loads = assets.urdf_loads();
  batch.prepare_wall_s = seconds_since(prepare_start);

  const auto start = wall_clock::now();
  std::mutex progress_mutex;
  std::size_t done = 0;
  for_each_parallel(batch.runs.size(), batch.jobs, [&](std::size_t i) {
    if (interrupt_requested()) return;  // not started: left out
    BatchRunResult& r = batch.runs[i];
    RunOptions run_options;
    run_options.seed = r.seed;
    if (!options.out_dir.empty()) run_options.out_dir = options.out_dir / r.folder;
    r.result = run_scenario(*r.prepared, run_options);
    if (!r.result.history.empty()) {
      double total = 0.0;
      for (const auto& [robot, used] : history::energy_used(r.result.history)) total += used;
      r.energy_used_pct = total;
    }
    if (options.after_run) options.after_run(r);
    std::lock_guard lock{progress_mutex};
    ++done;
    if (options.on_progress) options.on_progress({done, batch.runs.size(), seconds_since(start)});
  });
  batch.wall_s = seconds_since(start);
  // Interrupted: the runs that ran to their end are the batch (the one cut short keeps its folder).
  std::erase_if(batch.runs, [](const BatchRunResult& r) {
    return r.result.summary.end_reason.empty() || r.result.summary.end_reason == "interrupted";
  });
  return batch;
}

} // namespace hemuro::runtime
