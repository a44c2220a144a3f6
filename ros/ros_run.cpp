#include "ros/ros_run.hpp"

#include "runtime/fleet_setup.hpp"

#include <spdlog/spdlog.h>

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

void use_ros_backend(const runtime::PreparedRun& run, runtime::RunOptions& options, RosWorldOptions ros) {
  if (run.backend != "ros") return;
  options.make_world = [ros](const runtime::PreparedRun& r) { return make_ros_run_world(r, ros); };
}

} // namespace hemuro::ros_bridge
