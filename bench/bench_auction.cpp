// bench_auction: Contract-Net allocation at 10, 100 and 1,000 robots.
//
// Each case: N generic robots spread over a 100 m x 100 m plane, N inspectPlace
// missions at random places offered at t = 0 by one owner, run in virtual time
// to completion. Printed per case and allocator: missions allocated per wall
// second, messages per allocated mission, and the actors' message rate; next
// to them, CAF's own message rate (ping-pong on the same virtual-time
// scheduler) measured in the same process.
//
// Usage: bench_auction [--quick]   (--quick: 10 and 100 robots only)

#include "actors/actor_base.hpp"
#include "config/model_file.hpp"
#include "protocols/registry.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/atom.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/scheduler/test_coordinator.hpp>
#include <caf/send.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

using namespace hemuro;

namespace {

using ping_atom = caf::atom_constant<caf::atom("ping")>;
using Ponger = caf::typed_actor<caf::replies_to<ping_atom, std::uint64_t>::with<std::uint64_t>>;

// Request/response round trips between two typed actors on the testing scheduler.
double caf_message_rate(std::uint64_t round_trips) {
  caf::actor_system_config cfg;
  cfg.set("scheduler.policy", caf::atom("testing"));
  caf::actor_system sys{cfg};
  auto& sched = dynamic_cast<caf::scheduler::test_coordinator&>(sys.scheduler());
  auto ponger = sys.spawn([]() -> Ponger::behavior_type { return {[](ping_atom, std::uint64_t n) { return n; }}; });
  auto pinger = sys.spawn([ponger, round_trips](caf::event_based_actor* self) {
    auto loop = std::make_shared<std::function<void(std::uint64_t)>>();
    *loop = [self, ponger, round_trips, loop](std::uint64_t n) {
      if (n == round_trips) return;
      self->request(ponger, caf::infinite, ping_atom::value, n + 1).then([loop](std::uint64_t m) { (*loop)(m); });
    };
    (*loop)(0);
  });
  const auto start = std::chrono::steady_clock::now();
  sched.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  caf::anon_send_exit(ponger, caf::exit_reason::user_shutdown);
  sched.run();
  return 2.0 * static_cast<double>(round_trips) / wall;
}

config::Scenario scenario(std::size_t robots, const std::string& allocator, const planning::RobotModel& model) {
  config::Scenario s;
  s.name = "bench_" + std::to_string(robots);
  s.file = "bench_auction";
  s.seed = 42;
  s.models.emplace(model.name, model);
  std::mt19937_64 rng(7 + robots);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  for (std::size_t i = 0; i < robots; ++i) {
    config::RobotSpec r;
    r.name = "R" + std::to_string(i);
    r.model = model.name;
    r.start.value = {coord(rng), coord(rng), 0};
    r.start.resolved = true;
    r.battery = 100.0;
    s.robots.push_back(r);
  }
  config::StationSpec station;
  station.name = "Owner";
  station.position.value = {0, 0, 0};
  station.position.resolved = true;
  s.stations.push_back(station);
  for (std::size_t i = 0; i < robots; ++i) {
    config::MissionSpec m;
    m.id = "M" + std::to_string(i);
    m.task = "inspectPlace";
    config::PositionRef goal;
    goal.value = {coord(rng), coord(rng), 0};
    goal.resolved = true;
    m.goals = {goal};
    m.deadline = 1000.0;
    m.owner = "Owner";
    s.missions.push_back(m);
  }
  s.auction.allocator = allocator;
  s.noise = {0.0, 0.0};
  s.max_time = 20000.0;
  return s;
}

} // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const auto model = config::load_robot_model(std::string{HEMURO_SOURCE_DIR} + "/models/generic_ugv.yaml");

  std::printf("caf_message_rate %.0f msg/s\n", caf_message_rate(500000));
  for (const std::string allocator : {"contract_net", "joint"}) {
    for (std::size_t robots : {std::size_t{10}, std::size_t{100}, std::size_t{1000}}) {
      if (quick && robots > 100) continue;
      const auto prepared = runtime::prepare_run(scenario(robots, allocator, model));
      const auto result = runtime::run_scenario(prepared, {});
      const auto& s = result.summary;
      std::size_t allocated = 0;
      for (const auto& m : result.missions) allocated += m.allocated >= 0;
      const std::string key = allocator + "_robots_" + std::to_string(robots);
      std::printf("%s_missions_allocated %zu missions\n", key.c_str(), allocated);
      std::printf("%s_missions_allocated_per_wall_s %.1f missions/s\n", key.c_str(), allocated / s.wall_s);
      std::printf("%s_messages_per_allocated_mission %.1f messages\n", key.c_str(),
                  static_cast<double>(s.messages) / static_cast<double>(allocated));
      std::printf("%s_actor_message_rate %.0f msg/s\n", key.c_str(), s.messages / s.wall_s);
      std::printf("%s_makespan %.1f s\n", key.c_str(), s.makespan_s);
      std::printf("%s_wall %.3f s\n", key.c_str(), s.wall_s);
      std::fflush(stdout);
    }
  }
  return 0;
}
