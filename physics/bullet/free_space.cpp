// A ground robot's free space (physics/free_space.hpp), read off the map and planner that the Bullet
// backend gives the robot's body, so that it is what a run plans on.

#include "physics/free_space.hpp"

#include "physics/bullet/bullet_world.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace hemuro::physics {

namespace detail {

GridPlanner* BulletWorld::ground_planner(RobotIndex index) {
  BulletRobot& robot = at(index);
  ensure_map(robot);
  return ground_.has_obstacles(robot.map) ? &ground_.planner(robot.map) : nullptr;
}

} // namespace detail

namespace {

// The free cells of `map`, numbered by region (4-connected), its margin and its geometry.
FreeSpaceRaster raster_of(const GroundMap& map) {
  const OccupancyGrid& blocked = map.blocked;
  FreeSpaceRaster r;
  r.x0 = blocked.origin().x();
  r.y0 = blocked.origin().y();
  r.resolution = blocked.resolution();
  r.width = blocked.width();
  r.height = blocked.height();
  r.clearance = map.clearance;
  r.cells.assign(blocked.size(), FreeSpaceRaster::margin);
  constexpr std::int32_t unlabelled = std::numeric_limits<std::int32_t>::max();
  for (std::size_t i = 0; i < blocked.size(); ++i)
    r.cells[i] = map.obstacles->occupied(i) ? FreeSpaceRaster::obstacle : blocked.occupied(i) ? FreeSpaceRaster::margin : unlabelled;
  std::vector<std::size_t> open;
  for (std::size_t seed = 0; seed < r.cells.size(); ++seed) {
    if (r.cells[seed] != unlabelled) continue;
    const std::int32_t region = r.regions++;
    r.cells[seed] = region;
    open.assign(1, seed);
    while (!open.empty()) {
      const Cell c = blocked.cell_at(open.back());
      open.pop_back();
      for (const Cell& n : {Cell(c.x() + 1, c.y()), Cell(c.x() - 1, c.y()), Cell(c.x(), c.y() + 1), Cell(c.x(), c.y() - 1)}) {
        if (!blocked.contains(n)) continue;
        const std::size_t i = blocked.index(n);
        if (r.cells[i] != unlabelled) continue;
        r.cells[i] = region;
        open.push_back(i);
      }
    }
  }
  return r;
}

// A world whose slab holds no geometry: one region, everywhere.
FreeSpaceRaster open_raster(const CompiledWorld& world, double resolution) {
  FreeSpaceRaster r;
  r.resolution = resolution;
  r.regions = 1;
  const auto& extent = world.world().extent;
  if (extent.isEmpty()) return r;
  const double padding = SlabSpec{}.padding;
  r.x0 = extent.min().x() - padding;
  r.y0 = extent.min().y() - padding;
  r.width = static_cast<int>(std::ceil((extent.max().x() - extent.min().x() + 2 * padding) / resolution));
  r.height = static_cast<int>(std::ceil((extent.max().y() - extent.min().y() + 2 * padding) / resolution));
  r.cells.assign(static_cast<std::size_t>(r.width) * r.height, 0);
  return r;
}

class PlannerFreeSpace final : public GroundFreeSpace {
public:
  PlannerFreeSpace(std::shared_ptr<const CompiledWorld> world, const BodySpec& body, double floor_z, BulletOptions options)
    : bullet_(world, options) {
    Pose at;
    at.position.z() = floor_z;
    planner_ = bullet_.ground_planner(bullet_.add_robot("free space", body, at));
    raster_ = planner_ ? raster_of(planner_->map()) : open_raster(*world, options.grid_resolution);
  }

  const FreeSpaceRaster& raster() const override { return raster_; }

  std::int32_t region_of(const Vec3& point) const override {
    if (!planner_) return 0;
    const GroundMap& map = planner_->map();
    const OccupancyGrid& grid = map.blocked;
    const Cell cell = grid.cell_of(point.head<2>());
    if (!grid.contains(cell)) return FreeSpaceRaster::obstacle;
    if (const std::int32_t here = raster_.cells[grid.index(cell)]; here >= 0) return here;
    // The planner starts a robot that stands too close to the geometry from the nearest free cell within reach.
    const double within = map.clearance + map.snap_distance;
    const int reach = static_cast<int>(std::ceil(within / grid.resolution()));
    double best = std::numeric_limits<double>::infinity();
    std::int32_t region = FreeSpaceRaster::margin;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const Cell c(cell.x() + dx, cell.y() + dy);
        const double d = std::hypot(dx, dy) * grid.resolution();
        if (d > within || d >= best || !grid.contains(c) || raster_.cells[grid.index(c)] < 0) continue;
        best = d;
        region = raster_.cells[grid.index(c)];
      }
    return region;
  }

  std::string route_problem(const Vec3& from, const Vec3& to) const override {
    if (!planner_) return "";
    const GridEndpoints ends = planner_->endpoints(from.head<2>(), to.head<2>());
    if (!ends.valid) return ends.reason;
    const OccupancyGrid& grid = planner_->map().blocked;
    if (raster_.cells[grid.index(ends.start)] != raster_.cells[grid.index(ends.goal)])
      return fmt::format("no path from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f}): no free cells connect them", from.x(),
                         from.y(), to.x(), to.y());
    return "";
  }

private:
  detail::BulletWorld bullet_;
  GridPlanner* planner_ = nullptr;
  FreeSpaceRaster raster_;
};

} // namespace

std::shared_ptr<const GroundFreeSpace> ground_free_space(std::shared_ptr<const CompiledWorld> world, const BodySpec& body,
                                                         double floor_z, BulletOptions options) {
  return std::make_shared<PlannerFreeSpace>(std::move(world), body, floor_z, options);
}

} // namespace hemuro::physics
