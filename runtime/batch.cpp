#include "runtime/batch.hpp"

#include "config/scenario_file.hpp"
#include "runtime/asset_cache.hpp"
#include "runtime/batch_identity.hpp"
#include "runtime/batch_manifest.hpp"
#include "runtime/batch_table.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/parallel.hpp"

#include <chrono>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

double seconds_since(wall_clock::time_point start) {
  return std::chrono::duration<double>(wall_clock::now() - start).count();
}

// The runs that share a scenario file and the sweep's values share one prepared run.
using ConfigurationKey = std::pair<std::string, config::ParameterSettings>;

struct Configuration {
  std::string name;                             // the scenario's
  std::uint64_t seed = 0;                       // the scenario's own
  bool needed = false;                          // some run of it is made here
  std::shared_ptr<const PreparedRun> prepared;
};

// Runs `job` for every key on `jobs` threads; rethrows the first error in the keys' order.
void for_each_configuration(std::map<ConfigurationKey, Configuration>& configurations, unsigned jobs,
                            const std::function<void(const ConfigurationKey&, Configuration&)>& job) {
  std::vector<std::pair<const ConfigurationKey*, Configuration*>> items;
  for (auto& [key, c] : configurations) items.emplace_back(&key, &c);
  std::vector<std::exception_ptr> errors(items.size());
  for_each_parallel(items.size(), jobs, [&](std::size_t i) {
    try {
      job(*items[i].first, *items[i].second);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  });
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

ShardManifest manifest_of(const BatchOptions& options, const BatchResult& batch, const std::vector<std::string>& identities,
                          const std::vector<std::filesystem::path>& folders, const std::vector<std::size_t>& shard_of) {
  ShardManifest m;
  m.kind = options.kind;
  m.version = hemuro_version();
  m.sweep_digest = batch.sweep_digest;
  m.shard = *options.shard;
  m.allocators = options.allocators;
  for (std::size_t i = 0; i < identities.size(); ++i)
    m.plan.push_back({identities[i], folders[i].generic_string(), shard_of[i]});
  m.jobs = batch.jobs;
  m.world_loads = batch.world_loads;
  m.urdf_loads = batch.urdf_loads;
  m.prepare_wall_s = batch.prepare_wall_s;
  return m;
}

} // namespace

BatchResult run_batch(const std::vector<BatchRun>& plan, const BatchOptions& options) {
  if ((options.shard || options.resume) && options.out_dir.empty())
    throw std::invalid_argument("batch: a shard or a resumed batch needs an output folder");
  BatchResult batch;
  batch.jobs = options.jobs ? options.jobs : default_jobs();
  batch.planned = plan.size();
  const auto prepare_start = wall_clock::now();
  const auto identities = run_identities(plan);
  batch.sweep_digest = sweep_digest(identities);
  const auto shard_of = options.shard ? assign_shards(plan, options.shard->count) : std::vector<std::size_t>(plan.size(), 0);
  const std::size_t mine = options.shard ? options.shard->index : 0;

  // Every configuration is loaded, so that every shard stops on the same bad value and knows every run's folder.
  std::map<ConfigurationKey, Configuration> configurations;
  for (const auto& run : plan) configurations[{run.scenario_file, run.settings}];
  for_each_configuration(configurations, batch.jobs, [](const ConfigurationKey& key, Configuration& c) {
    const auto scenario = config::load_scenario(key.first, key.second);
    c.name = scenario.name;
    c.seed = scenario.seed;
  });
  std::vector<std::filesystem::path> folders(plan.size());
  std::vector<std::uint64_t> seeds(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& c = configurations.at({plan[i].scenario_file, plan[i].settings});
    seeds[i] = plan[i].seed.value_or(c.seed);
    folders[i] = run_folder(i, plan.size(), c.name, plan[i].settings, seeds[i]);
  }

  // This batch's runs: those of its shard, less those complete already.
  std::vector<std::optional<RunRecord>> records(plan.size());
  std::vector<std::size_t> to_make;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (shard_of[i] != mine) continue;
    if (options.resume) {
      auto found = read_record(options.out_dir / folders[i]);
      if (found && found->identity == identities[i] && found->index == i && found->folder == folders[i].generic_string()) {
        records[i] = std::move(found);
        ++batch.resumed;
        continue;
      }
    }
    to_make.push_back(i);
    configurations.at({plan[i].scenario_file, plan[i].settings}).needed = true;
  }

  AssetCache assets;
  for_each_configuration(configurations, batch.jobs, [&](const ConfigurationKey& key, Configuration& c) {
    if (c.needed) c.prepared = std::make_shared<const PreparedRun>(prepare_run(config::load_scenario(key.first, key.second), assets));
  });
  batch.world_loads = assets.world_loads();
  batch.urdf_loads = assets.urdf_loads();
  batch.prepare_wall_s = seconds_since(prepare_start);

  std::optional<ShardManifest> manifest;
  if (options.shard) {
    manifest = manifest_of(options, batch, identities, folders, shard_of);
    write_manifest(shard_dir(options.out_dir, *options.shard), *manifest);
  }

  const auto start = wall_clock::now();
  std::mutex progress_mutex;
  std::size_t done = 0;
  for_each_parallel(to_make.size(), batch.jobs, [&](std::size_t k) {
    if (interrupt_requested()) return;  // not started: left out
    const std::size_t i = to_make[k];
    BatchRunResult r;
    r.index = i;
    r.run = plan[i];
    r.prepared = configurations.at({plan[i].scenario_file, plan[i].settings}).prepared;
    r.seed = seeds[i];
    r.folder = folders[i];
    RunOptions run_options;
    run_options.seed = r.seed;
    if (!options.out_dir.empty()) {
      run_options.out_dir = options.out_dir / r.folder;
      // What an earlier, unfinished or other run left there goes first: run.json last of all says complete.
      std::filesystem::remove_all(run_options.out_dir);
    }
    r.result = run_scenario(*r.prepared, run_options);
    if (options.after_run) options.after_run(r);
    // A run stopped by a signal is no result: it keeps its folder but gets no run.json (so --resume makes it
    // again), and the batch is the runs that ran to their end.
    if (r.result.summary.end_reason == "interrupted") return;
    auto record = make_record(i, identities[i], r.folder, *r.prepared, plan[i].settings, r.seed, r.result);
    if (!options.out_dir.empty()) write_record(run_options.out_dir, record);
    std::lock_guard lock{progress_mutex};
    records[i] = std::move(record);
    ++done;
    if (options.on_progress) options.on_progress({done, to_make.size(), seconds_since(start)});
  });
  batch.wall_s = seconds_since(start);
  batch.made = done;
  for (auto& r : records)
    if (r) batch.runs.push_back(std::move(*r));

  if (manifest) {
    const auto dir = shard_dir(options.out_dir, *options.shard);
    write_table_csv(dir / "table.csv", records_of(batch.runs));
    manifest->complete = batch.made == to_make.size();  // not when interrupted: its --resume makes the rest
    manifest->made = batch.made;
    manifest->resumed = batch.resumed;
    manifest->wall_s = batch.wall_s;
    write_manifest(dir, *manifest);
  }
  return batch;
}

} // namespace hemuro::runtime
