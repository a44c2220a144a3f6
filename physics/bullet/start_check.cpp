// Where a prepared run meets its world: a robot that starts outside the
// world's geometry or with its footprint in an obstacle would never be able to
// plan, so it would never bid, and nothing would say why.

#include "physics/assets/shape_bounds.hpp"
#include "physics/bullet/bullet_world.hpp"
#include "physics/compiled_world.hpp"

#include <fmt/format.h>

#include <cmath>

namespace hemuro::physics {

namespace {

// Whether `point` lies inside the closed mesh of `shape`: an odd number of triangles crossed by a
// ray from it (slightly tilted, so that it misses edges). Meshes are surfaces: a robot inside a
// closed one sees free cells around it, and no way out.
bool inside_mesh(const Shape& shape, const Vec3& point) {
  const Eigen::Vector3d local = shape.pose.inverse() * point;
  const Eigen::Vector3d dir = Eigen::Vector3d(1.0, 1.3e-3, 2.9e-3).normalized();
  int crossings = 0;
  const auto& v = shape.mesh->vertices;
  for (const auto& t : shape.mesh->triangles) {
    const Eigen::Vector3d a = v[t[0]].cast<double>(), e1 = v[t[1]].cast<double>() - a, e2 = v[t[2]].cast<double>() - a;
    const Eigen::Vector3d p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d s = local - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double w = dir.dot(q) / det;
    if (w < 0 || u + w > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

} // namespace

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
  const double z_min = robot.ground_z + options_.floor_clearance, z_max = robot.ground_z + robot.slab_height;
  if (clear >= robot.footprint) {
    const Vec3 centre(at_xy.x(), at_xy.y(), (z_min + z_max) / 2);
    for (const Shape& shape : world_->shapes)
      if (shape.kind == ShapeKind::mesh && shape_bounds(shape).contains(centre) && inside_mesh(shape, centre))
        return fmt::format("starts at ({:.2f}, {:.2f}) inside an obstacle: within the closed mesh of {}", at_xy.x(),
                           at_xy.y(), shape.origin);
    return "";
  }
  std::string what = "geometry";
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
