#pragma once
// A 2-D occupancy grid of the static geometry in a horizontal slab, its
// distance transform and its inflation by a robot radius. Built once per
// (world, slab) and shared read-only.

#include "physics/static_world.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace hemuro::physics {

using Vec2 = Eigen::Vector2d;
using Cell = Eigen::Vector2i; // (column along +x, row along +y)

class OccupancyGrid {
public:
  OccupancyGrid() = default;
  // Cell (0, 0) spans [origin.x, origin.x + resolution) x [origin.y, origin.y + resolution).
  OccupancyGrid(const Vec2& origin, double resolution, int width, int height);

  const Vec2& origin() const { return origin_; }       // world frame [m]
  double resolution() const { return resolution_; }    // cell edge [m]
  int width() const { return width_; }                 // cells along +x
  int height() const { return height_; }               // cells along +y
  std::size_t size() const { return cells_.size(); }

  bool contains(const Cell& cell) const { return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width_ && cell.y() < height_; }
  std::size_t index(const Cell& cell) const { return static_cast<std::size_t>(cell.y()) * width_ + cell.x(); }
  Cell cell_at(std::size_t index) const { return Cell(static_cast<int>(index % width_), static_cast<int>(index / width_)); }
  Cell cell_of(const Vec2& point) const; // the cell containing `point` (may lie outside the grid)
  Vec2 centre(const Cell& cell) const;   // world frame [m]

  // Outside the grid counts as occupied.
  bool occupied(const Cell& cell) const { return !contains(cell) || cells_[index(cell)] != 0; }
  bool occupied(std::size_t index) const { return cells_[index] != 0; }
  void set(const Cell& cell, bool occupied) { cells_[index(cell)] = occupied ? 1 : 0; }
  void set(std::size_t index, bool occupied) { cells_[index] = occupied ? 1 : 0; }
  std::size_t occupied_count() const;
  const std::vector<std::uint8_t>& cells() const { return cells_; }

  // Marks every cell that the convex polygon (vertices in order, world frame) overlaps.
  void fill_convex(const std::vector<Vec2>& polygon);

private:
  Vec2 origin_ = Vec2::Zero();
  double resolution_ = 0.05;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> cells_; // row-major, 1 = occupied
};

struct SlabRaster {
  double z_min = 0.05; // [m] world frame; geometry below (floors, ground paint) is no obstacle
  double z_max = 0.3;  // [m] world frame; geometry above (table tops over the robot) is no obstacle
  double resolution = 0.05; // [m]
  double padding = 0.5;     // [m] free margin around the world's extent
};

// Every cell that static geometry inside the slab overlaps. Convex primitives
// (box, cylinder, sphere) are filled solid, meshes by their triangles; planes are skipped.
OccupancyGrid rasterise_slab(const StaticWorld& world, const SlabRaster& slab);

// Distance [m] from each cell's centre to the nearest occupied cell's centre
// (exact Euclidean transform; 0 in occupied cells, +inf when nothing is occupied).
std::vector<float> obstacle_distance(const OccupancyGrid& grid);

// Occupied where the distance is below `radius` [m].
OccupancyGrid inflate(const OccupancyGrid& grid, const std::vector<float>& distance, double radius);

} // namespace hemuro::physics
