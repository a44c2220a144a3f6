// bench_physics: the Bullet backend in the project's hospital world. Prints one
// figure per line, `name value [unit]`:
//   grid_build               rasterising, distance transform and inflation for one robot size
//   planner_astar_cold       one A* query with smoothing between two named positions (mean path length next)
//   estimate_field_cold      the first estimate to a goal: its distance field is built as far as needed
//   estimate_field_warm      an estimate from a new start to a goal whose field exists (descent + smoothing)
//   estimate_cached          a repeated estimate
//   realtime_factor          simulated seconds per wall second: four robots (two ROSbots, two Pioneers at the
//                            thesis's starts) driving mission-like routes between the named positions at a
//                            20 Hz control rate, contacts checked every step; then the run's step time,
//                            motions completed and failed, distance driven against planned, contacts
//   peak_rss                 VmHWM of /proc/self/status (most of it is loading the SDF world)
// SPDLOG_LEVEL=debug shows replans, stepping aside and contacts as they happen.

#include "physics/navigation/ground_planner.hpp"
#include "physics/navigation/occupancy_grid.hpp"
#include "physics/urdf_loader.hpp"
#include "physics/world.hpp"
#include "physics/world_loader.hpp"

#include <spdlog/cfg/env.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace hemuro::physics;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

BodySpec body(const std::string& model) {
  const std::filesystem::path root = HEMURO_SOURCE_DIR;
  BodySpec spec;
  spec.model = model;
  if (model == "rosbot2") {
    spec.drive = DriveKind::skid_steer;
    spec.limits = {0.5, 1.0, 1.5, 0.2, 0.5, 1.5};
  } else {
    spec.drive = DriveKind::differential;
    spec.limits = {0.32, 0.8, 1.2, 0.2, 0.5, 1.5};
  }
  spec.geometry = load_urdf(root / "models" / "urdf" / (model + ".urdf"), {root / "models"});
  spec.radius = spec.geometry->footprint_radius;
  spec.height = spec.geometry->extent.max().z();
  return spec;
}

double peak_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0.0;
}

struct Route {
  std::string name;
  std::string model;
  Pose start;
  std::vector<std::string> goals; // visited in a loop
};

} // namespace

int main() {
  spdlog::cfg::load_env_levels(); // e.g. SPDLOG_LEVEL=debug
  const std::filesystem::path root = HEMURO_SOURCE_DIR;
  const auto hospital = load_world(root / "worlds" / "hospital" / "hospital.sdf");
  const BodySpec rosbot = body("rosbot2");
  const BodySpec pioneer = body("p3dx");
  auto position = [&](const std::string& name) { return hospital->waypoints.at(name); };
  auto pose = [](double x, double y) {
    Pose p;
    p.position = Vec3(x, y, 0);
    return p;
  };

  // -- grid build: one robot size, from the StaticWorld to the inflated grid --
  {
    const int repeats = 10;
    const auto start = Clock::now();
    std::size_t occupied = 0;
    for (int i = 0; i < repeats; ++i) {
      SlabRaster slab;
      slab.z_min = 0.05;
      slab.z_max = pioneer.height;
      const OccupancyGrid grid = rasterise_slab(*hospital, slab);
      const std::vector<float> distance = obstacle_distance(grid);
      occupied += inflate(grid, distance, pioneer.radius + 0.085).occupied_count();
    }
    std::printf("grid_build %.2f ms\n", seconds_since(start) / repeats * 1e3);
    if (occupied == 0) return 1;
  }

  // -- planner queries between the named positions --
  {
    GroundPlanner ground(compile_world(hospital), GroundPlannerOptions{});
    const auto map = ground.map_for(pioneer.radius, pioneer.height, 0.0);
    std::vector<Vec2> places;
    for (const auto& [name, at] : hospital->waypoints) places.push_back(at.head<2>());
    int queries = 0;
    double length = 0.0;
    auto start = Clock::now();
    for (const Vec2& from : places)
      for (const Vec2& to : places)
        if (from != to) {
          length += ground.planner(map).plan(from, to).length;
          ++queries;
        }
    std::printf("planner_astar_cold %.3f ms\n", seconds_since(start) / queries * 1e3);
    std::printf("planner_astar_mean_path %.2f m\n", length / queries);

    start = Clock::now();
    for (const Vec2& to : places) ground.estimate(map, Vec2(4, 7), to);
    std::printf("estimate_field_cold %.3f ms\n", seconds_since(start) / places.size() * 1e3);

    int warm = 0;
    start = Clock::now();
    for (const Vec2& from : places)
      for (const Vec2& to : places)
        if (from != to) {
          ground.estimate(map, from + Vec2(0.013, -0.021), to);
          ++warm;
        }
    std::printf("estimate_field_warm %.3f ms\n", seconds_since(start) / warm * 1e3);

    const int repeats = 100000;
    start = Clock::now();
    double sink = 0.0;
    for (int i = 0; i < repeats; ++i) sink += ground.estimate(map, places[i % places.size()] + Vec2(0.013, -0.021), places[(i + 3) % places.size()]).length;
    std::printf("estimate_cached %.3f us\n", seconds_since(start) / repeats * 1e6);
    if (sink < 0.0) return 1;
  }

  // -- four robots on mission-like routes --
  const std::vector<Route> routes = {
    {"Thor", "rosbot2", pose(4, 7), {"Room01", "Storage01", "Reception", "Room02", "BigRoom01", "Storage01"}},
    {"Afrodite", "p3dx", pose(-2, 7), {"Room03", "Storage02", "BigRoom03", "Reception", "Room04", "Storage02"}},
    {"Zeus", "rosbot2", pose(-4, 7), {"Room04", "BigRoom02", "Room02", "Reception", "Storage02", "Room03"}},
    {"Athena", "p3dx", pose(2, 7), {"BigRoom01", "Storage02", "Room01", "BigRoom02", "Storage01", "Reception"}},
  };
  auto world = make_bullet_world(hospital);
  std::vector<RobotIndex> robots;
  std::vector<std::size_t> next_goal(routes.size(), 0);
  std::vector<double> resume_at(routes.size(), 0.0);
  for (const Route& route : routes) robots.push_back(world->add_robot(route.name, route.model == "rosbot2" ? rosbot : pioneer, route.start));

  const double control_period = 0.05; // [s] 20 Hz
  const double duration = 3600.0;     // [s] simulated
  const double task_pause = 2.0;      // [s] a pick-up or drop-off between two goals
  int completed = 0, failed = 0;
  double planned = 0.0;
  const auto start = Clock::now();
  long steps = 0;
  std::vector<bool> driving(routes.size(), false);
  while (world->time() < duration) {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const MotionStatus& motion = world->robot(robots[i]).motion;
      if (driving[i]) {
        if (motion.phase == MotionPhase::active) continue;
        driving[i] = false;
        resume_at[i] = world->time() + task_pause;
        if (motion.phase == MotionPhase::succeeded) {
          ++completed;
        } else {
          ++failed;
          std::fprintf(stderr, "t=%.0f %s -> %s: %s\n", world->time(), routes[i].name.c_str(),
                       routes[i].goals[(next_goal[i] - 1) % routes[i].goals.size()].c_str(), motion.failure.c_str());
        }
      }
      if (world->time() < resume_at[i]) continue;
      const Vec3 goal = position(routes[i].goals[next_goal[i]++ % routes[i].goals.size()]);
      planned += world->estimate_path(robots[i], world->robot(robots[i]).pose.position, goal, false).length;
      world->command(robots[i], MotionCommand{MotionKind::navigate, goal, 1.0, 600.0});
      driving[i] = true;
    }
    world->step(control_period);
    ++steps;
  }
  const double wall = seconds_since(start);
  double driven = 0.0;
  for (RobotIndex r : robots) driven += world->robot(r).odometer;
  std::printf("realtime_factor %.0f\n", world->time() / wall);
  std::printf("simulated %.0f s\n", world->time());
  std::printf("world_step %.2f us\n", wall / steps * 1e6);
  std::printf("motions_completed %d\n", completed);
  std::printf("motions_failed %d\n", failed);
  std::printf("driven %.1f m\n", driven);
  std::printf("driven_vs_planned %.3f\n", driven / planned);
  std::printf("contacts_robot_world %llu\n", static_cast<unsigned long long>(world->contacts().robot_world));
  std::printf("contacts_robot_robot %llu\n", static_cast<unsigned long long>(world->contacts().robot_robot));
  std::printf("peak_rss %.1f MB\n", peak_rss_mb());
  return 0;
}
