// The ros1 module's entry (ros/ros1/ros1_module.hpp).
#include "ros/ros1/ros1_module.hpp"

#include "modules/module_entry.hpp"
#include "ros/ros1/ros1_middleware.hpp"

namespace {
const hemuro::ros_bridge::ros1::Ros1Module table{&hemuro::ros_bridge::ros1::open};
}

HEMURO_MODULE_ENTRY(table)
