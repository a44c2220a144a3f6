// Where a prepared run meets its world: a robot that starts outside the
// world's geometry or with its footprint in an obstacle would never be able to
// plan, so it would never bid, and nothing would say why.

#include "physics/assets/shape_bounds.hpp"
#include "physics/bullet/bullet_world.hpp"
#include "physics/compiled_world.hpp"

#include <fmt/format.h>

namespace hemuro::physics {

namespace detail {

std::string BulletWorld::start_problem(RobotIndex index) {
  BulletRobot& robot = at(index);
  const Vec2 at_xy = robot.state.pose.position.head<2>();
  ensure_map(robot);
  if (!ground_.has_obstacles(robot.map)) return "";
  const GroundMap& map = ground_.map(robot.map);
  const Cell cell = map.obstacles->cell_of(at_xy);
  if (!map.obstacles->contains(cell))
    return fmt::format("starts at ({:.2f}, {:.2f}), outside the world's occupancy grid", at_xy.x(), at_xy.y());
  const double clear = (*map.distance)[map.obstacles->index(cell)];
  if (clear >= robot.footprint) return "";
  std::string what = "geometry";
  const double z_min = robot.ground_z + options_.floor_clearance, z_max = robot.ground_z + robot.slab_height;
  for (const Shape& shape : world_->shapes) {
    const Eigen::AlignedBox3d b = shape_bounds(shape);
    if (b.isEmpty() || b.max().z() < z_min || b.min().z() > z_max) continue;
    const Vec2 nearest = at_xy.cwiseMax(b.min().head<2>()).cwiseMin(b.max().head<2>());
    if ((nearest - at_xy).norm() < robot.footprint) {
      what = shape.origin;
      break;
    }
  }
  return fmt::format("starts at ({:.2f}, {:.2f}) inside an obstacle: {} is {:.2f} m from its centre, within its "
                     "footprint radius of {:.2f} m",
                     at_xy.x(), at_xy.y(), what, clear, robot.footprint);
}

} // namespace detail

std::string start_problem(const std::shared_ptr<const CompiledWorld>& world, const BodySpec& body, const Pose& start,
                          BulletOptions options) {
  const Eigen::AlignedBox3d& extent = world->world().extent;
  if (extent.isEmpty()) return "";
  const Vec3 p = start.position;
  const double margin = SlabSpec{}.padding;
  if (p.x() < extent.min().x() - margin || p.x() > extent.max().x() + margin || p.y() < extent.min().y() - margin ||
      p.y() > extent.max().y() + margin)
    return fmt::format("starts at ({:.2f}, {:.2f}), outside the world, whose geometry spans x {:.2f}..{:.2f}, "
                       "y {:.2f}..{:.2f} m",
                       p.x(), p.y(), extent.min().x(), extent.max().x(), extent.min().y(), extent.max().y());
  if (body.drive == DriveKind::quadrotor) return "";
  detail::BulletWorld bullet(world, options);
  return bullet.start_problem(bullet.add_robot("start check", body, start));
}

} // namespace hemuro::physics
