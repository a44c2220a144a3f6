#pragma once
// Where a ground robot can stand and where it can drive, without a run: the occupancy grid that the
// Bullet backend's ground planner uses for the robot's body (cells whose centre keeps its footprint,
// with the planning margin, off the geometry of its slab), split into regions of connected free
// cells (as the planner moves: a diagonal step only past two free cells, so 4-connected). What
// `hemuro check` holds goals, starts and charging spots to, and what `hemuro check --plan` draws.

#include "physics/body.hpp"
#include "physics/compiled_world.hpp"
#include "physics/types.hpp"
#include "physics/world.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hemuro::physics {

struct FreeSpaceRaster {
  static constexpr std::int32_t obstacle = -2;  // the geometry itself
  static constexpr std::int32_t margin = -1;    // free of geometry, but too close to it for the robot's footprint
  double x0 = 0.0, y0 = 0.0;                    // [m] the corner of cell (0, 0); cell (i, j) spans [x0 + i r, x0 + (i + 1) r) x ...
  double resolution = 0.05;                     // [m] r
  int width = 0, height = 0;                    // cells along +x, +y
  std::vector<std::int32_t> cells;              // row-major from (0, 0): obstacle, margin, or the free region's number (>= 0)
  std::int32_t regions = 0;
  double clearance = 0.0;                       // [m] least distance of a free cell's centre to the geometry
};

class GroundFreeSpace {
public:
  virtual ~GroundFreeSpace() = default;
  virtual const FreeSpaceRaster& raster() const = 0;
  // The region of a robot standing at `point` (where the planner would start it from: the nearest
  // free cell when it stands too close to the geometry), or a negative value when it cannot stand there.
  virtual std::int32_t region_of(const Vec3& point) const = 0;
  // Why a robot standing at `from` could not drive to `to` ("" when it can): in the planner's words
  // (outside the map, inside an obstacle, too close to one) or because no free cells connect them.
  virtual std::string route_problem(const Vec3& from, const Vec3& to) const = 0;
};

// The free space of a ground robot of `body` on the floor at height `floor_z`. Throws LoadError as
// the grids do (CompiledWorld::slab_grids).
std::shared_ptr<const GroundFreeSpace> ground_free_space(std::shared_ptr<const CompiledWorld> world, const BodySpec& body,
                                                         double floor_z = 0.0, BulletOptions options = {});

} // namespace hemuro::physics
