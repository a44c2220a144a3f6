#include "ros/ros1/ros1_middleware.hpp"

#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/BatteryState.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>

namespace hemuro::ros_bridge::ros1 {

namespace {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// A battery message's level [%]: its percentage (0..1), or charge over capacity; none when it has neither.
std::optional<double> level_of(const sensor_msgs::BatteryState& b) {
  if (std::isfinite(b.percentage) && b.percentage >= 0.0f) return std::min(100.0, 100.0 * b.percentage);
  if (std::isfinite(b.charge) && std::isfinite(b.capacity) && b.capacity > 0.0f)
    return std::clamp(100.0 * b.charge / b.capacity, 0.0, 100.0);
  return std::nullopt;
}

class Ros1Robot final : public RobotLink {
public:
  Ros1Robot(::ros::NodeHandle& nh, const std::string& name)
    : action_("/" + name + "/move_base"), client_(nh, action_, false) {
    odom_ = nh.subscribe<nav_msgs::Odometry>("/" + name + "/odom", 10, [this](const nav_msgs::OdometryConstPtr& m) {
      PoseReading r;
      r.pose = {m->pose.pose.position.x, m->pose.pose.position.y, m->pose.pose.position.z,
                yaw_of(m->pose.pose.orientation)};
      // The twist is in the child frame (the robot's base): turn it into the world frame.
      const double c = std::cos(r.pose.yaw), s = std::sin(r.pose.yaw);
      r.vx = c * m->twist.twist.linear.x - s * m->twist.twist.linear.y;
      r.vy = s * m->twist.twist.linear.x + c * m->twist.twist.linear.y;
      pose_ = r;
    });
    battery_ = nh.subscribe<sensor_msgs::BatteryState>("/" + name + "/battery", 10,
                                                       [this](const sensor_msgs::BatteryStateConstPtr& m) {
                                                         if (auto l = level_of(*m)) level_ = l;
                                                       });
  }

  const std::string& action_name() const override { return action_; }
  bool server_connected() const override { return client_.isServerConnected(); }

  void send_goal(const PlanarPose& goal) override {
    move_base_msgs::MoveBaseGoal g;
    g.target_pose.header.frame_id = "map";
    g.target_pose.header.stamp = ::ros::Time::now();
    g.target_pose.pose.position.x = goal.x;
    g.target_pose.pose.position.y = goal.y;
    g.target_pose.pose.position.z = goal.z;
    g.target_pose.pose.orientation.z = std::sin(goal.yaw / 2.0);
    g.target_pose.pose.orientation.w = std::cos(goal.yaw / 2.0);
    client_.sendGoal(g);
    sent_ = true;
  }

  void cancel_goal() override {
    if (sent_) client_.cancelGoal();
  }

  GoalStatus goal() const override {
    if (!sent_) return {};
    const auto s = client_.getState();
    using S = actionlib::SimpleClientGoalState;
    const bool connected = client_.isServerConnected();
    switch (s.state_) {
      case S::PENDING: return {connected ? GoalPhase::pending : GoalPhase::lost, s.text_};
      case S::ACTIVE: return {connected ? GoalPhase::active : GoalPhase::lost, s.text_};
      case S::SUCCEEDED: return {GoalPhase::succeeded, s.text_};
      case S::ABORTED: return {GoalPhase::aborted, s.text_};
      case S::REJECTED: return {GoalPhase::rejected, s.text_};
      case S::PREEMPTED:
      case S::RECALLED: return {GoalPhase::cancelled, s.text_};
      case S::LOST: return {GoalPhase::lost, s.text_};
    }
    return {GoalPhase::lost, s.text_};
  }

  std::optional<PoseReading> pose() const override { return pose_; }
  std::optional<double> battery() const override { return level_; }

private:
  std::string action_;
  mutable MoveBaseClient client_;
  ::ros::Subscriber odom_, battery_;
  bool sent_ = false;
  std::optional<PoseReading> pose_;
  std::optional<double> level_;
};

class Ros1Session final : public RobotSession {
public:
  Ros1Session() { nh_.setCallbackQueue(&queue_); }
  ~Ros1Session() override { queue_.clear(); }

  std::unique_ptr<RobotLink> robot(const std::string& name) override { return std::make_unique<Ros1Robot>(nh_, name); }
  void spin() override { queue_.callAvailable(::ros::WallDuration(0)); }

private:
  ::ros::CallbackQueue queue_;  // declared before the handle: the robots' callbacks live in it
  ::ros::NodeHandle nh_;
};

class Ros1Missions final : public MissionChannel {
public:
  explicit Ros1Missions(const std::string& ns) {
    nh_.setCallbackQueue(&queue_);
    const std::string base = "/" + ns + "/";
    add_ = nh_.subscribe<std_msgs::String>(base + "add_mission", 100, [this](const std_msgs::StringConstPtr& m) {
      received_.push_back({MissionRequest::Kind::add, m->data});
    });
    cancel_ = nh_.subscribe<std_msgs::String>(base + "cancel_mission", 100, [this](const std_msgs::StringConstPtr& m) {
      received_.push_back({MissionRequest::Kind::cancel, m->data});
    });
    answers_ = nh_.advertise<std_msgs::String>(base + "answers", 100);
    missions_ = nh_.advertise<std_msgs::String>(base + "missions", 1, true);
    agents_ = nh_.advertise<std_msgs::String>(base + "agents", 1, true);
  }
  ~Ros1Missions() override { queue_.clear(); }

  std::vector<MissionRequest> poll() override {
    queue_.callAvailable(::ros::WallDuration(0));
    return std::exchange(received_, {});
  }
  void publish_answer(const std::string& json) override { publish(answers_, json); }
  void publish_missions(const std::string& json) override { publish(missions_, json); }
  void publish_agents(const std::string& json) override { publish(agents_, json); }

private:
  static void publish(const ::ros::Publisher& p, const std::string& json) {
    std_msgs::String m;
    m.data = json;
    p.publish(m);
  }

  ::ros::CallbackQueue queue_;
  ::ros::NodeHandle nh_;
  ::ros::Subscriber add_, cancel_;
  ::ros::Publisher answers_, missions_, agents_;
  std::vector<MissionRequest> received_;
};

class Ros1Middleware final : public Middleware {
public:
  std::string describe() const override { return "ROS 1 at " + ::ros::master::getURI(); }
  std::unique_ptr<RobotSession> robots() override { return std::make_unique<Ros1Session>(); }
  std::unique_ptr<MissionChannel> missions(const std::string& ns) override { return std::make_unique<Ros1Missions>(ns); }
};

} // namespace

std::shared_ptr<Middleware> open() {
  static std::mutex mutex;
  static std::shared_ptr<Middleware> opened;
  std::lock_guard lock(mutex);
  if (opened) return opened;
  if (!::ros::isInitialized()) {
    ::ros::M_string remappings;
    ::ros::init(remappings, "hemuro",
                ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
  }
  ::ros::master::setRetryTimeout(::ros::WallDuration(2.0));
  if (!::ros::master::check())
    throw MiddlewareUnavailable("no ROS master answers at " + ::ros::master::getURI() +
                                " (start roscore, or set ROS_MASTER_URI)");
  ::ros::start();
  opened = std::make_shared<Ros1Middleware>();
  return opened;
}

} // namespace hemuro::ros_bridge::ros1
