#pragma once
// ROS 1 (roscpp, actionlib) behind ros/middleware.hpp.
//   robot R: actionlib client of /R/move_base (move_base_msgs/MoveBaseAction, goals in the "map" frame),
//            subscriber of /R/odom (nav_msgs/Odometry) and /R/battery (sensor_msgs/BatteryState)
//   hemuro:  subscribes /<ns>/add_mission and /<ns>/cancel_mission, publishes /<ns>/answers,
//            /<ns>/missions and /<ns>/agents (std_msgs/String, JSON; the last two latched)
// The node is initialised once per process (ros::init), anonymously, without a SIGINT handler;
// ROS_MASTER_URI, ROS_IP and ROS_HOSTNAME are read from the environment as roscpp does.

#include "ros/middleware.hpp"

namespace hemuro::ros_bridge::ros1 {

std::shared_ptr<Middleware> open();

} // namespace hemuro::ros_bridge::ros1
