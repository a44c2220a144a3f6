#include "ros/ros_run.hpp"

#include "runtime/fleet_setup.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace hemuro::ros_bridge {

std::shared_ptr<physics::World> make_ros_run_world(const runtime::PreparedRun& run, RosWorldOptions options) {
  const auto middleware = open_middleware();
  std::unique_ptr<physics::World> model = run.scenario.world.kind == "sdf" ? physics::make_bullet_world(run.compiled)
                                                                           : physics::make_kinematic_world(run.compiled);
  std::shared_ptr<physics::World> world = make_ros_world(std::move(model), middleware->robots(), options);
  runtime::add_robots(run, *world);
  spdlog::info("ros backend: {} robots through {}", world->robot_count(), middleware->describe());
  return world;
}

std::unique_ptr<MissionInterface> use_ros_backend(const runtime::PreparedRun& run, runtime::RunOptions& options,
                                                  RosRunOptions ros) {
  if (run.backend != "ros") return nullptr;
  if (options.realtime <= 0)
    throw std::invalid_argument(run.scenario.file + ": the ros backend drives real robots: it runs in real time "
                                "only (hemuro run --realtime)");
  const auto middleware = open_middleware();
  options.make_world = [world = ros.world](const runtime::PreparedRun& r) { return make_ros_run_world(r, world); };
  if (!options.control) options.control = std::make_shared<runtime::RunControl>(options.realtime <= 0);
  return std::make_unique<MissionInterface>(middleware->missions(ros.ns), web::scene_of(run.scenario, *run.world),
                                            options.control, ros.interface);
}

} // namespace hemuro::ros_bridge
