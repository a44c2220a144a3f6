#include "ros/middleware.hpp"

#if HEMURO_WITH_ROS1
#include "ros/ros1/ros1_middleware.hpp"
#endif

namespace hemuro::ros_bridge {

bool middleware_built() { return HEMURO_WITH_ROS1 != 0; }

std::shared_ptr<Middleware> open_middleware() {
#if HEMURO_WITH_ROS1
  return ros1::open();
#else
  throw MiddlewareUnavailable("hemuro was built without ROS: install ROS 1 (scripts/bootstrap) and configure again");
#endif
}

} // namespace hemuro::ros_bridge
