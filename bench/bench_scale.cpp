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
//
// Usage: bench_scale [--quick] [--backend kinematic|bullet] [--cases 100x1000,300x3000,...]
//                    [--offer-to K] [--allocator NAME] [--out DIR]
//   default cases 100x1000, 300x3000, 1000x10000; --quick: 100x1000 only.

#include "config/model_file.hpp"
#include "physics/compiled_world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <spdlog/spdlog.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace hemuro;

namespace {

constexpr double kSide = 100.0;        // [m]
constexpr double kRowPitch = 5.0;      // [m] shelf rows every 5 m, aisles between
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

// Shelves 1 m deep, 8 m long, on rows y = 5, 10, ..., 95, with a cross aisle every 10 m.
std::shared_ptr<const physics::StaticWorld> warehouse() {
  auto w = std::make_shared<physics::StaticWorld>();
  w->name = "generated_warehouse";
  physics::Shape floor;
  floor.kind = physics::ShapeKind::plane;
  floor.size = physics::Vec3::UnitZ();
  floor.origin = "floor";
  w->shapes.push_back(floor);
  w->extent.setEmpty();
  for (double y = kRowPitch; y < kSide - 1e-9; y += kRowPitch)
    for (double x = 5.0; x < kSide; x += 10.0) {
      physics::Shape shelf;
      shelf.kind = physics::ShapeKind::box;
      shelf.size = {8.0, 1.0, 2.0};
      shelf.pose.translation() = physics::Vec3{x, y, 1.0};
      shelf.origin = "shelf at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      w->extent.extend(physics::Vec3{x - 4.0, y - 0.5, 0.0});
      w->extent.extend(physics::Vec3{x + 4.0, y + 0.5, 2.0});
      w->shapes.push_back(std::move(shelf));
    }
  return w;
}

// A free place in an aisle: y between two rows of shelves.
planning::Position aisle_point(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> aisle(0, static_cast<int>(kSide / kRowPitch) - 1);
  std::uniform_real_distribution<double> x(1.0, kSide - 1.0);
  return {x(rng), kRowPitch * aisle(rng) + 0.5 * kRowPitch, 0.0};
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
  for (std::size_t i = 0; i < c.robots; ++i) {
    config::RobotSpec r;
    r.name = "R" + std::to_string(i);
    // No drones: a Clover redirected to charge while airborne never reaches the spot, and one whose
    // battery sits between the low threshold and its next mission's needs never charges (core issues).
    const std::size_t slot = i % 20;  // 35 % P3DX, 35 % ROSbot, 30 % generic UGV
    r.model = slot < 7 ? "p3dx" : slot < 14 ? "rosbot2" : "generic_ugv";
    r.start = at(aisle_point(rng));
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

void run_case(const Case& c, const std::string& backend, const std::string& allocator, std::uint32_t offer_to) {
  auto prepared = runtime::prepare_run(scenario(c, allocator, offer_to));
  prepared.compiled = physics::compile_world(warehouse());
  prepared.world = prepared.compiled->world_ptr();
  prepared.backend = backend;
  runtime::RunOptions options;
  options.trace_level = actors::TraceLevel::missions;
  options.trace_samples = false;
  options.log_level = out_dir.empty() ? actors::LogLevel::off : actors::LogLevel::info;
  if (!out_dir.empty()) options.out_dir = out_dir + "/" + std::to_string(c.robots) + "x" + std::to_string(c.missions);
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
  std::fflush(stdout);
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
  std::string backend = "kinematic", allocator = "contract_net";
  std::uint32_t offer_to = 8;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--quick") cases = {{100, 1000}};
    else if (a == "--backend" && more) backend = argv[++i];
    else if (a == "--cases" && more) cases = parse_cases(argv[++i]);
    else if (a == "--offer-to" && more) offer_to = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
    else if (a == "--allocator" && more) allocator = argv[++i];
    else if (a == "--out" && more) out_dir = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_scale [--quick] [--backend kinematic|bullet] [--cases RxM,...] "
                           "[--offer-to K] [--allocator NAME] [--out DIR]\n");
      return 1;
    }
  }
  for (const auto& c : cases) {
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0) {
      try {
        run_case(c, backend, allocator, offer_to);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_scale: %zux%zu: %s\n", c.robots, c.missions, e.what());
        std::_Exit(1);
      }
      std::_Exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return 1;
  }
  return 0;
}
