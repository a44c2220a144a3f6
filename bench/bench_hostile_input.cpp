// bench_hostile_input: the wall time and peak memory of `hemuro check` on every hostile file of
// issue 9 (test/config/hostile_inputs.hpp), each in its own process, without any memory limit.
// The issue asks for exit 1 in under 5 s and under 1 GB; the last two lines are the worst cases.
//
// Also the worst file the YAML limits let through to the parser (2 MiB of nested lists, which yaml-cpp
// scans whole before its first event), and `check` of the largest legitimate scenario: 10,000
// missions (the mission limit).

#include "test/cli/cli_process.hpp"
#include "test/config/hostile_inputs.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;
using namespace hemuro::test;

namespace {

// A fresh folder per case, removed after it.
struct CaseDir {
  fs::path path = fs::temp_directory_path() / ("hemuro_bench_hostile_" + std::to_string(getpid()));
  CaseDir() { fs::create_directories(path); }
  ~CaseDir() { fs::remove_all(path); }
};

CliRun check(const fs::path& scenario) {
  CliOptions options;
  options.address_space_mb = 0;
  options.deadline_s = 120;
  return run_hemuro({"check", scenario.string()}, options);
}

} // namespace

int main() {
  double worst_wall = 0.0;
  long worst_rss = 0;
  for (const auto& c : hostile::cases()) {
    CaseDir dir;
    const CliRun run = check(c.write(dir.path).scenario);
    std::printf("%s_exit %d\n", c.name.c_str(), run.exit_code);
    std::printf("%s_wall_s %.3f s\n", c.name.c_str(), run.wall_s);
    std::printf("%s_max_rss_mb %.1f MB\n", c.name.c_str(), run.max_rss_kb / 1024.0);
    worst_wall = std::max(worst_wall, run.wall_s);
    worst_rss = std::max(worst_rss, run.max_rss_kb);
  }
  {
    CaseDir dir;
    const auto file = hostile::write_file(dir.path / "nested.yaml", "name: " + std::string((2u << 20) - 8, '[') + "\n");
    const CliRun run = check(file);
    std::printf("nested_lists_2MiB_exit %d\n", run.exit_code);
    std::printf("nested_lists_2MiB_wall_s %.3f s\n", run.wall_s);
    std::printf("nested_lists_2MiB_max_rss_mb %.1f MB\n", run.max_rss_kb / 1024.0);
    worst_wall = std::max(worst_wall, run.wall_s);
    worst_rss = std::max(worst_rss, run.max_rss_kb);
  }
  {
    CaseDir dir;  // the most nodes a file may hold: 62,000 named positions of 4 nodes each
    std::string positions = "\n  A: [0, 0]\n  B: [10, 0]\n  CS: [5, 5]";
    for (int i = 0; i < 62000; ++i) positions += "\n  P" + std::to_string(i) + ": [" + std::to_string(i % 1000) + ", 1]";
    const CliRun run = check(hostile::write_file(dir.path / "nodes.yaml", hostile::scenario({{"positions", positions}})));
    std::printf("legitimate_248000_nodes_exit %d\n", run.exit_code);
    std::printf("legitimate_248000_nodes_wall_s %.3f s\n", run.wall_s);
    std::printf("legitimate_248000_nodes_max_rss_mb %.1f MB\n", run.max_rss_kb / 1024.0);
  }
  {
    CaseDir dir;
    const auto file = hostile::write_file(dir.path / "large.yaml",
                                          hostile::scenario({{"mission_rounds", "10000"}, {"run", "{max_time: 9000}"}}));
    const CliRun run = check(file);
    std::printf("legitimate_10000_missions_exit %d\n", run.exit_code);
    std::printf("legitimate_10000_missions_wall_s %.3f s\n", run.wall_s);
    std::printf("legitimate_10000_missions_max_rss_mb %.1f MB\n", run.max_rss_kb / 1024.0);
  }
  std::printf("hostile_worst_wall_s %.3f s\n", worst_wall);
  std::printf("hostile_worst_max_rss_mb %.1f MB\n", worst_rss / 1024.0);
}
