#pragma once
// A ROS 1 graph of a test process's own: a roscore on loopback at a free port (ROS_MASTER_URI, ROS_IP
// and ROS_HOSTNAME set for this process and its children, logs in a folder of its own) and the fake
// robots a test starts (test/ros/fake_move_base.cpp), all stopped by pid at the end. One per process:
// a process's ROS node knows one master (ros::init reads ROS_MASTER_URI once).

#include "ros/middleware.hpp"
#include "child_process.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace hemuro::test {

inline int free_loopback_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof a;
  int port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0)
    port = ntohs(a.sin_port);
  close(fd);
  return port;
}

// Why this machine cannot run the ROS tests, or "".
inline std::string ros_missing() {
  if (!ros_bridge::middleware_built()) return "hemuro was built without ROS 1";
  if (!std::filesystem::exists(ROSCORE)) return "roscore is not installed (ros-core)";
  if (!std::filesystem::exists(FAKE_MOVE_BASE)) return "the fake_move_base helper was not built";
  if (!std::filesystem::exists(ROSTOPIC)) return "rostopic is not installed (ros-core)";
  return {};
}

struct FakeRobot {
  std::string name;
  double x = 0, y = 0;
  std::vector<std::string> options;  // --speed 1 --abort-goals 1 ...
};

class RosGraph {
public:
  RosGraph() {
    folder_ = std::filesystem::temp_directory_path() / ("hemuro-ros-test-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder_);
    const int port = free_loopback_port();
    const std::string uri = "http://127.0.0.1:" + std::to_string(port);
    setenv("ROS_MASTER_URI", uri.c_str(), 1);
    setenv("ROS_IP", "127.0.0.1", 1);
    setenv("ROS_HOSTNAME", "127.0.0.1", 1);
    setenv("ROS_HOME", folder_.c_str(), 1);
    setenv("ROS_LOG_DIR", (folder_ / "log").c_str(), 1);
    setenv("PYTHONUNBUFFERED", "1", 1);  // rostopic's output reaches its log as it comes
    port_ = std::to_string(port);
    start_roscore();
  }
  ~RosGraph() {
    robots_.clear();
    roscore_.reset();
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }

  // The process's middleware, once the master answers (at most `seconds`).
  std::shared_ptr<ros_bridge::Middleware> connect(double seconds = 60.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      try {
        return ros_bridge::open_middleware();
      } catch (const ros_bridge::MiddlewareUnavailable&) {
        if (std::chrono::steady_clock::now() > until) throw;
        // roslaunch gives its master 10 s to come up; on a loaded machine it may not, and gives up.
        if (!roscore_->running()) {
          if (++roscore_starts_ > 3) throw;
          start_roscore();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
    }
  }

  void start(const FakeRobot& r) {
    std::vector<std::string> argv{FAKE_MOVE_BASE, r.name, std::to_string(r.x), std::to_string(r.y)};
    argv.insert(argv.end(), r.options.begin(), r.options.end());
    robots_.push_back(std::make_unique<ChildProcess>(argv, (folder_ / (r.name + ".log")).string()));
  }

  // Until every robot's action server, odometry and battery are heard (at most `seconds`).
  bool wait_for_robots(const std::shared_ptr<ros_bridge::Middleware>& middleware, const std::vector<std::string>& names,
                       double seconds = 20.0) {
    auto session = middleware->robots();
    std::vector<std::unique_ptr<ros_bridge::RobotLink>> links;
    for (const auto& n : names) links.push_back(session->robot(n));
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      session->spin();
      if (std::all_of(links.begin(), links.end(),
                      [](const auto& l) { return l->server_connected() && l->pose() && l->battery(); }))
        return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  // A ROS command-line tool (rostopic ...) in the graph, its output in the test's folder.
  std::unique_ptr<ChildProcess> tool(std::vector<std::string> argv, const std::string& log) {
    return std::make_unique<ChildProcess>(argv, (folder_ / log).string());
  }
  // Until `log` holds `text` (at most `seconds`).
  bool wait_for_text(const std::string& log, const std::string& text, double seconds = 10.0) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (read(log).find(text) == std::string::npos) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return true;
  }
  std::string read(const std::string& log) const {
    std::ifstream in(folder_ / log);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  void stop_robots() { robots_.clear(); }

  bool all_running() const {
    for (const auto& r : robots_)
      if (!r->running()) return false;
    return roscore_->running();
  }

private:
  void start_roscore() {
    roscore_.reset();
    roscore_ = std::make_unique<ChildProcess>(std::vector<std::string>{ROSCORE, "-p", port_},
                                              (folder_ / "roscore.log").string());
  }

  std::filesystem::path folder_;
  std::string port_;
  int roscore_starts_ = 1;
  std::unique_ptr<ChildProcess> roscore_;
  std::vector<std::unique_ptr<ChildProcess>> robots_;
};

} // namespace hemuro::test
