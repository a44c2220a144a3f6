// The thesis's sweep (sweeps/thesis.yaml: Table 14's six hospital
// configurations and Table 15's two warehouse pairs x both allocators x 5
// seeds, 80 runs) as `hemuro batch` runs it, without writing files.
//   build/bench/bench_batch [--jobs N]
// Prints: runs, jobs, runs_per_second (running only), world_loads, urdf_loads,
// prepare_s (loading and checking every run), run_s, wall_s (both), missions_lost.

#include "config/sweep.hpp"
#include "runtime/batch.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

int main(int argc, char** argv) {
  using namespace hemuro;
  unsigned jobs = 0;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--jobs") == 0) jobs = static_cast<unsigned>(std::atoi(argv[i + 1]));
  const std::filesystem::path root = HEMURO_SOURCE_DIR;
  const auto plan = runtime::plan_batch(config::load_sweep_file((root / "sweeps" / "thesis.yaml").string()));
  runtime::BatchOptions options;
  options.jobs = jobs;
  const auto batch = runtime::run_batch(plan, options);
  std::size_t lost = 0;
  for (const auto& r : batch.runs) lost += r.result.summary.missions_lost + r.result.summary.missions_unfinished;
  std::printf("runs %zu\n", batch.runs.size());
  std::printf("jobs %u\n", batch.jobs);
  std::printf("runs_per_second %.2f\n", batch.wall_s > 0 ? batch.runs.size() / batch.wall_s : 0.0);
  std::printf("world_loads %zu\n", batch.world_loads);
  std::printf("urdf_loads %zu\n", batch.urdf_loads);
  std::printf("prepare_s %.3f s\n", batch.prepare_wall_s);
  std::printf("run_s %.3f s\n", batch.wall_s);
  std::printf("wall_s %.3f s\n", batch.prepare_wall_s + batch.wall_s);
  std::printf("missions_lost %zu\n", lost);
  return 0;
}
