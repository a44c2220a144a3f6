// bench_startup: the `hemuro` command as a user runs it, each time a new process: its start
// (`hemuro --help`) and the hospital's 4 robots x 32 missions (`hemuro run scenarios/hospital.yaml
// --set robots=4 --set rounds=4`) with a warm cache of compiled worlds (one run first), whole-process
// real-time factor = simulated makespan / the process's wall time (issue 19: goal 10,000x, at least
// 3,000x). The machine may be shared: each figure is the minimum and the median of --repeat runs, with
// the 1-minute load average beside it; the processes' CPU time (user + system) is less sensitive to the load.
//
//   bench_startup [--hemuro PATH] [--repeat N] [--out DIR]
//     --hemuro  the command to measure (default: this build's)
//     --repeat  runs per figure (default 15)
//     --out     the runs' output folder (default: a folder under the system's temporary folder, on its
//               disk: the journals' fdatasync are part of what a user waits for)

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace fs = std::filesystem;

namespace {

double load_average() {
  double one = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &one) != 1) one = -1.0;
    std::fclose(f);
  }
  return one;
}

struct Timing {
  double wall = 0.0;  // [s] from its start to its exit
  double cpu = 0.0;   // [s] user + system, of the process itself
};

// Runs `program args` in the source folder with stdout and stderr to `log`; its times. Throws when it fails.
Timing timed_run(const std::string& program, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> words{program};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, HEMURO_SOURCE_DIR);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot start " + program);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec / 1e6; };
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    throw std::runtime_error(program + " " + args.front() + " failed (status " + std::to_string(status) + "):\n" + output);
  }
  return {wall, seconds(usage.ru_utime) + seconds(usage.ru_stime)};
}

struct Figure {
  std::vector<double> values;
  std::vector<double> loads;  // the load average after each run
  double min() const { return *std::min_element(values.begin(), values.end()); }
  double median() const {
    auto v = values;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  }
  double load() const { return *std::max_element(loads.begin(), loads.end()); }
};

void print(const char* name, const Figure& f, double scale, const char* unit) {
  std::printf("%s_min %.4g %s\n", name, f.min() * scale, unit);
  std::printf("%s_median %.4g %s\n", name, f.median() * scale, unit);
  std::printf("%s_load_1min_max %.2f\n", name, f.load());
}

} // namespace

int main(int argc, char** argv) {
  std::string hemuro = HEMURO_CLI;
  int repeat = 15;
  fs::path out = fs::temp_directory_path() / ("hemuro_bench_startup_" + std::to_string(getpid()));
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--hemuro") hemuro = argv[i + 1];
    else if (option == "--repeat") repeat = std::max(1, std::atoi(argv[i + 1]));
    else if (option == "--out") out = argv[i + 1];
    else {
      std::fprintf(stderr, "bench_startup: unknown option %s\n", option.c_str());
      return 1;
    }
  }
  fs::create_directories(out);
  const fs::path log = out / "output.log";
  try {
    std::printf("load_1min_at_start %.2f\n", load_average());
    Figure help, help_cpu;
    for (int i = 0; i < repeat; ++i) {
      const Timing t = timed_run(hemuro, {"--help"}, log);
      help.values.push_back(t.wall);
      help_cpu.values.push_back(t.cpu);
      help.loads.push_back(load_average());
      help_cpu.loads.push_back(help.loads.back());
    }
    print("help_wall", help, 1e3, "ms");
    print("help_cpu", help_cpu, 1e3, "ms");

    const std::vector<std::string> run{"run", "scenarios/hospital.yaml", "--set", "robots=4", "--set", "rounds=4",
                                       "--quiet", "--force", "--out", (out / "hospital").string()};
    timed_run(hemuro, run, log);  // the cache of compiled worlds warm, as for a user's second run
    Figure wall, cpu, rtf, run_phase;
    double makespan = 0.0;
    for (int i = 0; i < repeat; ++i) {
      const Timing t = timed_run(hemuro, run, log);
      const double w = t.wall;
      cpu.values.push_back(t.cpu);
      std::ifstream summary_file(out / "hospital" / "summary.json");
      const auto summary = nlohmann::json::parse(summary_file);
      if (summary.at("missions_completed").get<int>() != 32)
        throw std::runtime_error("the hospital 4 x 32 completed " + summary.at("missions_completed").dump() + " of 32");
      makespan = summary.at("makespan_s").get<double>();
      wall.values.push_back(w);
      rtf.values.push_back(makespan / w);
      run_phase.values.push_back(summary.at("wall_s").get<double>());
      const double l = load_average();
      for (auto* f : {&wall, &cpu, &rtf, &run_phase}) f->loads.push_back(l);
    }
    std::printf("hospital_4x32_makespan %.2f s\n", makespan);
    print("hospital_4x32_process_wall", wall, 1.0, "s");
    print("hospital_4x32_process_cpu", cpu, 1.0, "s");
    print("hospital_4x32_run_phase_wall", run_phase, 1.0, "s");
    std::sort(rtf.values.begin(), rtf.values.end());
    std::printf("hospital_4x32_process_realtime_factor_best %.0f x\n", rtf.values.back());
    std::printf("hospital_4x32_process_realtime_factor_median %.0f x\n", rtf.median());
    std::printf("load_1min_at_end %.2f\n", load_average());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_startup: %s\n", e.what());
    return 1;
  }
  fs::remove_all(out);
  return 0;
}
