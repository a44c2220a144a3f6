// A fake ROS robot for the ros backend's tests: an actionlib move_base server at /<robot>/move_base
// that drives straight to each goal at the model's speed, odometry on /<robot>/odom (50 Hz) and a
// battery on /<robot>/battery (sensor_msgs/BatteryState, 5 Hz) that drains per metre driven.
//
//   fake_move_base ROBOT X Y [--speed M_PER_S] [--time-scale F] [--battery PERCENT]
//                  [--drain PERCENT_PER_M] [--abort-goals N]
//
// --time-scale F: the robot lives in the run's simulated time, F simulated seconds per wall second
// (hemuro run --realtime=F). --abort-goals N: the first N goals are aborted, as move_base does when it
// finds no path. Ends on SIGINT.

#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/BatteryState.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace {

struct Options {
  std::string robot;
  double x = 0, y = 0;
  double speed = 1.0, time_scale = 1.0, battery = 100.0, drain = 0.0;
  int abort_goals = 0;
};

struct Body {
  std::mutex mutex;
  double x = 0, y = 0, yaw = 0, speed = 0, battery = 100;
};

Options parse(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: fake_move_base ROBOT X Y [--speed S] [--time-scale F] [--battery P] [--drain P] "
                         "[--abort-goals N]\n");
    std::exit(1);
  }
  Options o;
  o.robot = argv[1];
  o.x = std::atof(argv[2]);
  o.y = std::atof(argv[3]);
  for (int i = 4; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (k == "--speed") o.speed = v;
    else if (k == "--time-scale") o.time_scale = v;
    else if (k == "--battery") o.battery = v;
    else if (k == "--drain") o.drain = v;
    else if (k == "--abort-goals") o.abort_goals = static_cast<int>(v);
  }
  return o;
}

} // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fake_move_base", ros::init_options::AnonymousName);
  const Options o = parse(argc, argv);
  ros::NodeHandle nh;
  Body body;
  body.x = o.x;
  body.y = o.y;
  body.battery = o.battery;
  int to_abort = o.abort_goals;

  using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;
  Server* server_ptr = nullptr;
  Server server(nh, "/" + o.robot + "/move_base", [&](const move_base_msgs::MoveBaseGoalConstPtr& goal) {
    if (to_abort > 0) {
      --to_abort;
      server_ptr->setAborted(move_base_msgs::MoveBaseResult{}, "fake robot: told to abort this goal");
      return;
    }
    const double gx = goal->target_pose.pose.position.x, gy = goal->target_pose.pose.position.y;
    ros::WallRate rate(100.0);
    auto last = ros::WallTime::now();
    while (ros::ok()) {
      rate.sleep();
      const auto now = ros::WallTime::now();
      const double dt = (now - last).toSec() * o.time_scale;  // simulated seconds
      last = now;
      if (server_ptr->isPreemptRequested()) {
        std::lock_guard lock(body.mutex);
        body.speed = 0;
        server_ptr->setPreempted();
        return;
      }
      std::lock_guard lock(body.mutex);
      const double dx = gx - body.x, dy = gy - body.y, left = std::hypot(dx, dy);
      const double step = std::min(left, o.speed * dt);
      if (left > 1e-9) {
        body.yaw = std::atan2(dy, dx);
        body.x += step * dx / left;
        body.y += step * dy / left;
        body.battery = std::max(0.0, body.battery - o.drain * step);
      }
      body.speed = o.speed;
      if (left - step < 0.01) {
        body.speed = 0;
        server_ptr->setSucceeded();
        return;
      }
    }
  }, false);
  server_ptr = &server;
  server.start();

  ros::Publisher odom = nh.advertise<nav_msgs::Odometry>("/" + o.robot + "/odom", 10);
  ros::Publisher battery = nh.advertise<sensor_msgs::BatteryState>("/" + o.robot + "/battery", 10);
  ros::WallRate rate(50.0);
  for (unsigned tick = 0; ros::ok(); ++tick) {
    nav_msgs::Odometry m;
    sensor_msgs::BatteryState b;
    {
      std::lock_guard lock(body.mutex);
      m.header.stamp = ros::Time::now();
      m.header.frame_id = "odom";
      m.child_frame_id = o.robot + "/base_link";
      m.pose.pose.position.x = body.x;
      m.pose.pose.position.y = body.y;
      m.pose.pose.orientation.z = std::sin(body.yaw / 2);
      m.pose.pose.orientation.w = std::cos(body.yaw / 2);
      m.twist.twist.linear.x = body.speed;
      b.percentage = static_cast<float>(body.battery / 100.0);
    }
    odom.publish(m);
    if (tick % 10 == 0) {
      b.header.stamp = ros::Time::now();
      b.present = true;
      b.charge = b.capacity = b.design_capacity = std::nanf("");
      battery.publish(b);
    }
    ros::spinOnce();
    rate.sleep();
  }
  return 0;
}
