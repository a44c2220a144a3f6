#pragma once
// A point in the world frame [m]. Planning is pure C++: no Eigen, no CAF.

#include <cmath>

namespace hemuro::planning {

struct Position {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;

  friend bool operator==(const Position&, const Position&) = default;
};

inline double distance(const Position& a, const Position& b) {
  return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

inline double distance_2d(const Position& a, const Position& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

} // namespace hemuro::planning
