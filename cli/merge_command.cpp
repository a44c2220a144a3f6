#include "cli/sweep_commands.hpp"

#include "report/compare_report.hpp"
#include "runtime/batch_merge.hpp"
#include "runtime/compare.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>

namespace hemuro::cli {

namespace {

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

report::BatchFacts facts_of(const runtime::MergedBatch& merged) {
  report::BatchFacts f;
  f.runs = merged.run_folders.size();
  f.shards = merged.shards.size();
  for (const auto& s : merged.shards) {
    const auto& m = s.manifest;
    f.jobs = std::max(f.jobs, m.jobs);
    if (m.prepare_wall_s + m.wall_s > f.prepare_wall_s + f.wall_s) f.prepare_wall_s = m.prepare_wall_s, f.wall_s = m.wall_s;
    f.world_loads = std::max(f.world_loads, m.world_loads);
    f.urdf_loads = std::max(f.urdf_loads, m.urdf_loads);
    f.made += m.made;
    f.resumed += m.resumed;
  }
  return f;
}

} // namespace

int merge_batch(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs) {
  runtime::MergedBatch merged;
  try {
    merged = runtime::merge_shards(out, dirs);
  } catch (const runtime::MergeError& e) {
    std::fprintf(stderr, "hemuro: %s\n", e.what());
    return 1;
  }
  std::filesystem::create_directories(out);
  const auto records = merged.records();
  runtime::write_table_csv(out / "table.csv", records);
  const double table_mb = peak_memory_mb();
  auto facts = facts_of(merged);
  // The runs' own figures are the longest shard's: a merged batch's rate is over its made runs and that shard's time.
  std::printf("Merged %zu shard(s) of one sweep (digest %s): %zu runs into %s (peak memory %.0f MB after table.csv",
              merged.shards.size(), merged.sweep_digest.c_str(), facts.runs, out.string().c_str(), table_mb);
  if (merged.kind == "compare") {
    report::Comparison comparison;
    comparison.baseline = runtime::read_baseline(merged.first_shard().folder);
    comparison.rows = runtime::compare_rows(merged.allocators, records, comparison.baseline.bound());
    report::write_compare_report(out, comparison, facts, records);
    std::printf(", %.0f MB after the report)\n", peak_memory_mb());
    print_comparison(comparison, out);
    return 0;
  }
  const auto configurations = report::write_batch_report(out, facts, records);
  std::printf(", %.0f MB after the report)\n", peak_memory_mb());
  return print_batch_summary(facts, configurations, out);
}

} // namespace hemuro::cli
