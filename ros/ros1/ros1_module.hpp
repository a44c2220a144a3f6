#pragma once
// The ros1 module (libhemuro_ros1.so, modules/module.hpp): ROS 1 behind ros/middleware.hpp. The
// `hemuro` command opens it only for a run on the ros backend (ros/middleware_front.cpp), so that
// roscpp, actionlib, log4cxx, boost and ICU are not loaded otherwise; its entry is ros1_module.cpp.

#include "ros/middleware.hpp"

#include <memory>

namespace hemuro::ros_bridge::ros1 {

struct Ros1Module {
  std::shared_ptr<Middleware> (*open)();
};

} // namespace hemuro::ros_bridge::ros1
