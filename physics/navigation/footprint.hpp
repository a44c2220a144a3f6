#pragma once
// A ground robot's footprint: its collision shapes projected to the floor, as a
// convex polygon in its pose frame (+X forward), or a circle about the pose.
// The ground planner keeps the footprint, at the heading the robot drives, off
// the occupied cells of the world's occupancy grid (footprint_clear).

#include "physics/navigation/occupancy_grid.hpp"

#include <cstdint>
#include <vector>

namespace hemuro::physics {

struct Footprint {
  std::vector<Vec2> polygon; // convex, counter-clockwise, pose frame [m]; empty: a circle of `radius`
  double radius = 0.0;       // [m] the farthest point of the footprint from the pose (circumscribed)
  double inscribed = 0.0;    // [m] the nearest point of its outline from the pose (= radius for a circle)

  static Footprint circle(double radius);
  // The convex hull of `points`; a circle of the points' farthest distance when they span no area.
  static Footprint hull(std::vector<Vec2> points);
  bool round() const { return polygon.empty(); }
  // The polygon's vertices at a pose (world frame).
  std::vector<Vec2> placed(const Vec2& centre, double heading) const;
};

// Running counts of occupied cells along each row of a grid, for counting the occupied cells of a
// stretch of a row at once. Counts wrap at 2^16; a stretch is far shorter than that.
class RowCounts {
public:
  explicit RowCounts(const OccupancyGrid& grid);
  // Occupied cells with columns first..last of `row` (clamped to the grid).
  std::uint32_t occupied(int row, int first, int last) const;

private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint16_t> sums_; // (width + 1) per row
};

// Whether the footprint placed at `centre` with `heading` [rad] keeps `margin` [m] off the centre of every
// occupied cell of `grid` (`counts` are its RowCounts). Cells outside the grid count as free.
bool footprint_clear(const Footprint& footprint, const OccupancyGrid& grid, const RowCounts& counts,
                     const Vec2& centre, double heading, double margin);

} // namespace hemuro::physics
