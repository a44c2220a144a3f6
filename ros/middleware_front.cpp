// ros/middleware.hpp in the `hemuro` command built with ROS 1: the middleware from the ros1 module
// (ros/ros1/ros1_module.hpp), so that a process loads ROS only for a run on the ros backend.
#include "ros/middleware.hpp"

#include "modules/module.hpp"
#include "ros/ros1/ros1_module.hpp"

namespace hemuro::ros_bridge {

bool middleware_built() { return true; }

std::shared_ptr<Middleware> open_middleware() {
  try {
    return modules::table<ros1::Ros1Module>("ros1", "the ros backend (ROS 1)").open();
  } catch (const modules::ModuleError& e) {
    throw MiddlewareUnavailable(e.what());
  }
}

} // namespace hemuro::ros_bridge
