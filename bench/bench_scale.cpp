// bench_scale: allocation at scale on a generated warehouse.
//
// A 100 m x 100 m warehouse (rows of shelves, aisles between them), a mixed
// fleet (P3DX, ROSbot 2, generic UGV: three models of different skills), 50 charging stations and ten
// missions per robot arriving over the first 900 simulated seconds, offered by
// one owner to the k best candidates (offer_to). Each case runs in a child
// process of its own (so that its peak memory is its own) and prints:
//   <backend>_<robots>x<missions>_wall_s                 wall time of the run
//   <backend>_<robots>x<missions>_cpu_s                  its CPU time (user + system): on a shared
//                                                         machine, what the wall time would be alone
//   <backend>_<robots>x<missions>_peak_rss_mb            VmHWM of the child
//   <backend>_<robots>x<missions>_messages_per_mission   actor messages / allocated mission
//   <backend>_<robots>x<missions>_missions_completed     of the missions declared
//   <backend>_<robots>x<missions>_makespan_s             simulated
//   <backend>_<robots>x<missions>_stuck_reallocations    missions given back because a robot was stuck
// With --backend bullet each case runs on the kinematic backend too, and then
//   bullet_<robots>x<missions>_wall_vs_kinematic         Bullet's wall time / the kinematic one's
//   bullet_<robots>x<missions>_cpu_vs_kinematic          the same of CPU time (what counts on a shared machine)
//
// Cases written the way a user writes them (bench/user_scenario.hpp: the empty world, generic UGVs on a
// square, stations, 10 owners, arrivals over 600 s, every setting at the project's default) are
// scenario files run through `hemuro check` and `hemuro run` as child processes, with their full
// outputs (events.log, history, report), and print:
//   user_<robots>x<missions>_check_s                     wall time of `hemuro check` on the file
//   user_<robots>x<missions>_wall_s                      wall time of `hemuro run`, the whole process
//   user_<robots>x<missions>_cpu_s                       its CPU time (user + system)
//   user_<robots>x<missions>_peak_rss_mb                 its peak resident memory
//   user_<robots>x<missions>_messages_per_mission        actor messages / allocated mission
//   user_<robots>x<missions>_missions_completed          of the missions declared
//   user_<robots>x<missions>_makespan_s                  simulated
//
// Usage: bench_scale [--quick] [--backend kinematic|bullet] [--cases 100x1000,300x3000,...]
//                    [--offer-to K] [--allocator NAME] [--out DIR]
//                    [--user] [--user-cases 100x1000,...] [--no-sync] [--write FILE --case RxM]
//   default: the cases 100x1000, 300x3000, 1000x10000 and the user cases 100x1000, 1000x10000;
//   --quick: 100x1000 of each; --user: the user cases only (--user-cases to choose them, e.g.
//   10000x100000); --no-sync: run them with `hemuro run --no-sync` (journals not waited for on the disk);
//   --write FILE --case RxM: write that user scenario file and exit.
//   --out DIR: each run's outputs in DIR/<backend>_<robots>x<missions>.

#include "user_scenario.hpp"

#include "bench/generated_warehouse.hpp"
#include "config/model_file.hpp"
#include "physics/compiled_world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace hemuro;

namespace {

constexpr double kSide = bench::kWarehouseSide;
constexpr double kRowPitch = bench::kWarehouseRowPitch;
constexpr double kArrivals = 900.0;    // [s] missions arrive uniformly over this

struct Case {
  std::size_t robots = 0, missions = 0;
};

// [s] user + system CPU time of this process: the wall time's share that is ours on a shared machine.
double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  return 0.0;
}

// A free place in an aisle: y between two rows of shelves.
planning::Position aisle_point(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> aisle(0, static_cast<int>(kSide / kRowPitch) - 1);
  std::uniform_real_distribution<double> x(1.0, kSide - 1.0);
  return {x(rng), kRowPitch * aisle(rng) + 0.5 * kRowPitch, 0.0};
}

// Robots' starts in the aisles, kStartSpacing apart where the aisles have room (bodies that start on top of
// each other can never part); past kStartTries draws, one as near as it comes.
constexpr double kStartSpacing = 0.8; // [m] more than two P3DX radii (0.3 m) and the traffic guard
constexpr int kStartTries = 50;
std::vector<planning::Position> robot_starts(std::size_t robots, std::mt19937_64& rng) {
  std::vector<planning::Position> starts;
  std::map<std::pair<long, long>, std::vector<planning::Position>> cells; // kStartSpacing squares
  const auto cell = [](double v) { return static_cast<long>(std::floor(v / kStartSpacing)); };
  const auto clear = [&](const planning::Position& p) {
    for (long dy = -1; dy <= 1; ++dy)
      for (long dx = -1; dx <= 1; ++dx)
        for (const auto& q : cells[{cell(p.x) + dx, cell(p.y) + dy}])
          if (std::hypot(p.x - q.x, p.y - q.y) < kStartSpacing) return false;
    return true;
  };
  for (std::size_t i = 0; i < robots; ++i) {
    planning::Position p = aisle_point(rng);
    for (int tries = 1; tries < kStartTries && !clear(p); ++tries) p = aisle_point(rng);
    cells[{cell(p.x), cell(p.y)}].push_back(p);
    starts.push_back(p);
  }
  return starts;
}

config::PositionRef at(const planning::Position& p) {
  config::PositionRef r;
  r.value = p;
  r.resolved = true;
  return r;
}

config::Scenario scenario(const Case& c, const std::string& allocator, std::uint32_t offer_to) {
  config::Scenario s;
  s.name = "bench_scale_" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
  s.file = "bench_scale";
  s.seed = 42;
  const std::vector<std::string> model_names = {"p3dx", "rosbot2", "generic_ugv"};
  for (const auto& name : model_names) {
    auto m = config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/" + name + ".yaml");
    s.models.emplace(m.name, m);
  }
  std::mt19937_64 rng(1000 + c.robots);
  const auto starts = robot_starts(c.robots, rng);
  for (std::size_t i = 0; i < c.robots; ++i) {
    config::RobotSpec r;
    r.name = "R" + std::to_string(i);
    // No drones: a Clover redirected to charge while airborne never reaches the spot, and one whose
    // battery sits between the low threshold and its next mission's needs never charges (core issues).
    const std::size_t slot = i % 20;  // 35 % P3DX, 35 % ROSbot, 30 % generic UGV
    r.model = slot < 7 ? "p3dx" : slot < 14 ? "rosbot2" : "generic_ugv";
    r.start = at(starts[i]);
    r.battery = 100.0;
    s.robots.push_back(r);
  }
  using planning::Category;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) {
      config::StationSpec st;
      st.name = "S" + std::to_string(i) + "_" + std::to_string(j);
      st.position = at({5.0 + 10.0 * i, 2.5 + 20.0 * j, 0.0});
      int n = 0;
      for (double dx : {-2.0, -1.0, 0.0, 2.0}) {
        config::SpotDecl d;
        d.spec.name = "Spot" + std::to_string(++n);
        d.spec.categories = {Category::ugv};
        d.offset = {dx, 0.0, 0.0};
        st.spots.push_back(d);
      }
      config::SpotDecl air;
      air.spec.name = "Spot" + std::to_string(++n);
      air.spec.categories = {Category::uav};
      air.offset = {1.0, 0.0, 0.0};
      st.spots.push_back(air);
      s.stations.push_back(std::move(st));
    }
  std::uniform_real_distribution<double> arrival(0.0, kArrivals), unit(0.0, 1.0), near(-8.0, 8.0);
  for (std::size_t i = 0; i < c.missions; ++i) {
    config::MissionSpec m;
    m.id = "M" + std::to_string(i);
    const double kind = unit(rng);
    const auto first = aisle_point(rng);
    m.goals = {at(first)};
    if (kind < 0.35) {
      m.task = "inspectPlace";
      m.categories = {Category::ugv};
    } else if (kind < 0.70) {
      m.task = kind < 0.60 ? "deliverSmallSample" : "deliverBigSample";
      m.categories = {Category::ugv};
      if (kind >= 0.60) m.models = {"p3dx"};
      auto second = first;  // dropped off nearby, in an aisle
      second.x = std::clamp(first.x + near(rng), 1.0, kSide - 1.0);
      m.goals.push_back(at(second));
    } else {
      m.task = "measureTemperature";
      m.models = {"generic_ugv", "rosbot2"};
    }
    m.deadline = 1000.0;
    m.offer_at = arrival(rng);
    m.owner = "S0_0";
    s.missions.push_back(std::move(m));
  }
  s.auction.allocator = allocator;
  s.auction.offer_to = offer_to;
  s.noise = {0.0, 0.0};
  s.max_time = 20000.0;
  return s;
}

std::string out_dir;  // --out: the runs' outputs, for a look at what happened
bool no_sync = false; // --no-sync: user cases run with `hemuro run --no-sync`

struct Figures {
  double wall_s = 0.0, cpu_s = 0.0;
};

Figures run_case(const Case& c, const std::string& backend, const std::string& allocator, std::uint32_t offer_to) {
  auto prepared = runtime::prepare_run(scenario(c, allocator, offer_to));
  prepared.compiled = physics::compile_world(bench::generated_warehouse());
  prepared.world = prepared.compiled->world_ptr();
  prepared.backend = backend;
  runtime::RunOptions options;
  options.trace_level = actors::TraceLevel::missions;
  options.trace_samples = false;
  options.log_level = out_dir.empty() ? actors::LogLevel::off : actors::LogLevel::info;
  if (!out_dir.empty()) options.out_dir = out_dir + "/" + backend + "_" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
  const auto result = runtime::run_scenario(prepared, options);
  const auto& s = result.summary;
  std::size_t allocated = 0;
  for (const auto& m : result.missions) allocated += m.allocated >= 0;
  const std::string key = backend + "_" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
  std::printf("%s_wall_s %.2f s\n", key.c_str(), s.wall_s);
  std::printf("%s_cpu_s %.2f s\n", key.c_str(), cpu_s());
  std::printf("%s_peak_rss_mb %.0f MB\n", key.c_str(), peak_rss_mb());
  std::printf("%s_messages_per_mission %.1f messages\n", key.c_str(),
              allocated ? static_cast<double>(s.messages) / static_cast<double>(allocated) : 0.0);
  std::printf("%s_missions_completed %zu missions (of %zu, end: %s)\n", key.c_str(), s.missions_completed,
              s.missions_declared, s.end_reason.c_str());
  std::printf("%s_makespan_s %.1f s\n", key.c_str(), s.makespan_s);
  const auto stuck = s.reallocations_by_reason.find("stuck");
  std::printf("%s_stuck_reallocations %llu\n", key.c_str(),
              static_cast<unsigned long long>(stuck == s.reallocations_by_reason.end() ? 0 : stuck->second));
  std::fflush(stdout);
  return {s.wall_s, cpu_s()};
}

// Runs the case in a child process of its own (so that its peak memory is its own); its figures, or none.
std::optional<Figures> run_in_child(const Case& c, const std::string& backend, const std::string& allocator,
                                    std::uint32_t offer_to) {
  std::fflush(stdout);
  int channel[2];
  if (pipe(channel) != 0) return std::nullopt;
  const pid_t child = fork();
  if (child == 0) {
    close(channel[0]);
    try {
      const Figures figures = run_case(c, backend, allocator, offer_to);
      if (write(channel[1], &figures, sizeof figures) != static_cast<ssize_t>(sizeof figures)) std::_Exit(1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_scale: %zux%zu: %s\n", c.robots, c.missions, e.what());
      std::_Exit(1);
    }
    std::_Exit(0);
  }
  close(channel[1]);
  Figures figures;
  const bool got = read(channel[0], &figures, sizeof figures) == static_cast<ssize_t>(sizeof figures);
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return figures;
}

// -- user-written cases: scenario files through the hemuro command --

struct Child {
  int exit_code = -1;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // user + system: what the wall time would be alone, on a shared machine
  double peak_rss_mb = 0.0;
};

// Runs the hemuro command with `args`, its output into `log`.
Child run_hemuro(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  std::string program = HEMURO_CLI;
  argv.push_back(program.data());
  std::vector<std::string> copies = args;
  for (auto& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    execv(program.c_str(), argv.data());
    std::_Exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  Child c;
  c.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  c.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

// Missions of missions.csv that some robot was awarded.
std::size_t allocated_missions(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::size_t column = 0, at = 0;
  for (std::stringstream header(line); std::getline(header, line, ','); ++at)
    if (line == "allocated_s") column = at;
  std::size_t allocated = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column && std::getline(row, cell, ','); ++i) {}
    allocated += !cell.empty();
  }
  return allocated;
}

bool run_user_case(const Case& c, const std::string& dir) {
  bench::UserScenario u;
  u.robots = c.robots;
  u.missions = c.missions;
  const std::string name = bench::user_scenario_name(u);
  const std::string folder = dir + "/" + name;
  std::filesystem::create_directories(folder);
  const std::string file = folder + "/" + name + ".yaml";
  bench::write_user_scenario(u, file, std::string{HEMURO_SOURCE_DIR} + "/models");
  const std::string key = "user_" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
  const Child check = run_hemuro({"check", file}, folder + "/check.log");
  std::printf("%s_check_s %.2f s\n", key.c_str(), check.wall_s);
  if (check.exit_code != 0) {
    std::fprintf(stderr, "bench_scale: hemuro check %s failed (exit %d): see %s/check.log\n", file.c_str(),
                 check.exit_code, folder.c_str());
    return false;
  }
  std::vector<std::string> run_args = {"run", file, "--quiet", "--force", "--out", folder + "/out"};
  if (no_sync) run_args.push_back("--no-sync");
  const Child run = run_hemuro(run_args, folder + "/run.log");
  if (run.exit_code != 0 && run.exit_code != 2) {
    std::fprintf(stderr, "bench_scale: hemuro run %s failed (exit %d): see %s/run.log\n", file.c_str(), run.exit_code,
                 folder.c_str());
    return false;
  }
  const auto summary = nlohmann::json::parse(std::ifstream(folder + "/out/summary.json"));
  const std::size_t allocated = allocated_missions(folder + "/out/missions.csv");
  const double messages = summary.at("messages").get<double>();
  std::printf("%s_wall_s %.2f s\n", key.c_str(), run.wall_s);
  std::printf("%s_cpu_s %.2f s\n", key.c_str(), run.cpu_s);
  std::printf("%s_peak_rss_mb %.0f MB\n", key.c_str(), run.peak_rss_mb);
  std::printf("%s_messages_per_mission %.1f messages\n", key.c_str(), allocated ? messages / static_cast<double>(allocated) : 0.0);
  std::printf("%s_missions_completed %zu missions (of %zu, end: %s)\n", key.c_str(),
              summary.at("missions_completed").get<std::size_t>(), summary.at("missions_declared").get<std::size_t>(),
              summary.at("end_reason").get<std::string>().c_str());
  std::printf("%s_makespan_s %.1f s\n", key.c_str(), summary.at("makespan_s").get<double>());
  std::fflush(stdout);
  return true;
}

std::vector<Case> parse_cases(const std::string& text) {
  std::vector<Case> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    Case c;
    if (std::sscanf(item.c_str(), "%zux%zu", &c.robots, &c.missions) != 2 || c.robots == 0) {
      std::fprintf(stderr, "bench_scale: a case is ROBOTSxMISSIONS, not '%s'\n", item.c_str());
      std::exit(1);
    }
    out.push_back(c);
  }
  return out;
}

} // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);
  std::vector<Case> cases = {{100, 1000}, {300, 3000}, {1000, 10000}};
  std::vector<Case> user_cases = {{100, 1000}, {1000, 10000}};
  std::string backend = "kinematic", allocator = "contract_net", write_file, write_case = "1000x10000";
  std::uint32_t offer_to = 8;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--quick") cases = user_cases = {{100, 1000}};
    else if (a == "--backend" && more) backend = argv[++i];
    else if (a == "--cases" && more) cases = parse_cases(argv[++i]);
    else if (a == "--offer-to" && more) offer_to = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    else if (a == "--allocator" && more) allocator = argv[++i];
    else if (a == "--out" && more) out_dir = argv[++i];
    else if (a == "--user") cases.clear();
    else if (a == "--no-sync") no_sync = true;
    else if (a == "--user-cases" && more) user_cases = parse_cases(argv[++i]);
    else if (a == "--write" && more) write_file = argv[++i];
    else if (a == "--case" && more) write_case = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_scale [--quick] [--backend kinematic|bullet] [--cases RxM,...] "
                           "[--offer-to K] [--allocator NAME] [--out DIR] [--user] [--user-cases RxM,...] "
                           "[--no-sync] [--write FILE --case RxM]\n");
      return 1;
    }
  }
  if (!write_file.empty()) {
    const auto one = parse_cases(write_case);
    bench::UserScenario u;
    u.robots = one.front().robots;
    u.missions = one.front().missions;
    bench::write_user_scenario(u, write_file, std::string{HEMURO_SOURCE_DIR} + "/models");
    std::printf("wrote %s: %s\n", write_file.c_str(), bench::user_scenario_name(u).c_str());
    return 0;
  }
  for (const auto& c : cases) {
    const auto figures = run_in_child(c, backend, allocator, offer_to);
    if (!figures) return 1;
    if (backend != "bullet") continue;
    const auto kinematic = run_in_child(c, "kinematic", allocator, offer_to);
    if (!kinematic) return 1;
    const std::string key = "bullet_" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
    std::printf("%s_wall_vs_kinematic %.2f\n", key.c_str(), figures->wall_s / kinematic->wall_s);
    std::printf("%s_cpu_vs_kinematic %.2f\n", key.c_str(), figures->cpu_s / kinematic->cpu_s);
    std::fflush(stdout);
  }
  if (backend != "kinematic") return 0;  // the user cases are the empty world's
  const std::string user_dir = out_dir.empty() ? std::filesystem::temp_directory_path().string() + "/bench_scale_" +
                                                   std::to_string(getpid())
                                               : out_dir + "/user";
  bool ok = true;
  for (const auto& c : user_cases) ok = run_user_case(c, user_dir) && ok;
  if (out_dir.empty()) std::filesystem::remove_all(user_dir);
  return ok ? 0 : 1;
}
