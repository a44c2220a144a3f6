#include "physics/bullet/contact_counter.hpp"

#include <algorithm>

namespace hemuro::physics {
namespace {

constexpr std::uint64_t kRobotRobotBit = std::uint64_t{1} << 63;

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 31) | b; }

} // namespace

void ContactCounter::touch_robot_world(std::uint32_t robot, std::uint32_t static_object) {
  current_.push_back(key(robot, static_object));
}

void ContactCounter::touch_robot_robot(std::uint32_t robot_a, std::uint32_t robot_b) {
  current_.push_back(kRobotRobotBit | key(std::min(robot_a, robot_b), std::max(robot_a, robot_b)));
}

void ContactCounter::end_step() {
  std::sort(current_.begin(), current_.end());
  current_.erase(std::unique(current_.begin(), current_.end()), current_.end());
  started_.clear();
  auto before = previous_.begin();
  for (std::uint64_t pair : current_) {
    while (before != previous_.end() && *before < pair) ++before;
    if (before != previous_.end() && *before == pair) continue;
    const bool robots = (pair & kRobotRobotBit) != 0;
    ++(robots ? counts_.robot_robot : counts_.robot_world);
    started_.push_back({robots, static_cast<std::uint32_t>((pair & ~kRobotRobotBit) >> 31),
                        static_cast<std::uint32_t>(pair & ((std::uint64_t{1} << 31) - 1))});
  }
  previous_.swap(current_);
}

} // namespace hemuro::physics
