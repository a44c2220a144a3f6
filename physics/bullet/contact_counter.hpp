#pragma once
// Counts contact events: a pair that starts touching counts once, however many
// steps it stays in contact. Order-independent, so the count does not depend on
// the order in which the collision detection reports pairs.

#include "physics/world.hpp"

#include <cstdint>
#include <vector>

namespace hemuro::physics {

class ContactCounter {
public:
  // Between begin_step() and end_step(), report every pair touching in this step.
  void begin_step() { current_.clear(); }
  void touch_robot_world(std::uint32_t robot, std::uint32_t static_object);
  void touch_robot_robot(std::uint32_t robot_a, std::uint32_t robot_b);
  void end_step();

  ContactCounts counts() const { return counts_; }

  struct Pair {
    bool robot_robot = false;
    std::uint32_t a = 0, b = 0; // robot and static object, or two robots
  };
  // The pairs that started touching in the last step (for diagnostics).
  const std::vector<Pair>& started() const { return started_; }
  std::size_t touching() const { return previous_.size(); } // pairs in contact after the last step

private:
  std::vector<std::uint64_t> current_;
  std::vector<std::uint64_t> previous_;
  std::vector<Pair> started_;
  ContactCounts counts_;
};

} // namespace hemuro::physics
