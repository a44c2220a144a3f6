// The thesis's sweep (sweeps/thesis.yaml: Table 14's six hospital
// configurations and Table 15's two warehouse pairs x both allocators x 5
// seeds, 80 runs) as `hemuro batch` runs it, without writing run files; then,
// in a child process of its own (so that its peak memory is its own), a batch
// of 10,000 runs of scenarios/empty.yaml (seeds 1-10000) with its table.csv
// and report written into a temporary folder.
//   build/bench/bench_batch [--jobs N] [--skip-10000]
// Prints: runs, jobs, runs_per_second (running only), world_loads, urdf_loads,
// prepare_s (loading and checking every run), run_s, wall_s (both), missions_lost,
// runs_10000_wall_s, runs_10000_peak_rss_mb, runs_10000_report_kb (report.html and the runs' pages).

#include "config/sweep.hpp"
#include "report/batch_report.hpp"
#include "runtime/batch.hpp"
#include "runtime/batch_table.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using namespace hemuro;

// The child: the batch, its table and report; the size of the report's pages [KiB] as exit-free output on a pipe.
[[noreturn]] void ten_thousand(const fs::path& root, unsigned jobs, int out_fd) {
  config::Sweep sweep;
  sweep.groups = {{(root / "scenarios" / "empty.yaml").string(), {}, {}}};
  for (std::uint64_t s = 1; s <= 10000; ++s) sweep.seeds.push_back(s);
  runtime::BatchOptions options;
  options.jobs = jobs;
  const auto batch = runtime::run_batch(runtime::plan_batch(sweep), options);
  const fs::path dir = fs::temp_directory_path() / ("hemuro_bench_batch_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const auto records = runtime::records_of(batch.runs);
  runtime::write_table_csv(dir / "table.csv", records);
  report::write_batch_report(dir, report::facts_of(batch), records);
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".html") bytes += entry.file_size();
  fs::remove_all(dir);
  const auto text = std::to_string(bytes / 1024) + "\n";
  (void)!write(out_fd, text.data(), text.size());
  _exit(0);
}

} // namespace

int main(int argc, char** argv) {
  unsigned jobs = 0;
  bool skip_10000 = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--jobs") == 0 && i + 1 < argc) jobs = static_cast<unsigned>(std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--skip-10000") == 0) skip_10000 = true;
  }
  const fs::path root = HEMURO_SOURCE_DIR;

  // First, before this process has threads of its own to fork with.
  if (!skip_10000) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return 1;
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      close(pipe_fds[0]);
      ten_thousand(root, jobs, pipe_fds[1]);
    }
    close(pipe_fds[1]);
    char text[64] = {};
    const auto n = read(pipe_fds[0], text, sizeof text - 1);
    close(pipe_fds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || n <= 0) {
      std::fprintf(stderr, "bench_batch: the 10,000-run batch failed\n");
      return 1;
    }
    std::printf("runs_10000_wall_s %.1f s\n", wall);
    std::printf("runs_10000_peak_rss_mb %.1f MB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
    std::printf("runs_10000_report_kb %ld KB\n", std::atol(text));
  }

  const auto plan = runtime::plan_batch(config::load_sweep_file((root / "sweeps" / "thesis.yaml").string()));
  runtime::BatchOptions options;
  options.jobs = jobs;
  const auto batch = runtime::run_batch(plan, options);
  std::size_t lost = 0;
  for (const auto& r : batch.runs) lost += r.lost + r.unfinished;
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
