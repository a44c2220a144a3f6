// Where a prepared run meets its world: a robot that starts outside the world's geometry or with its
// footprint in an obstacle would never be able to plan, so it would never bid, and nothing would say
// why. The test is the ground planner's own: the robot's footprint, at its start heading, against the
// occupied cells of its slab, and a free cell for the planner within reach. Meshes are surfaces in that
// grid, so a start inside a closed one (every edge shared by two triangles) is refused as well; an open
// mesh, as published worlds' single-sided walls are, has no inside.

#include "physics/assets/shape_bounds.hpp"
#include "physics/bullet/bullet_scene.hpp"
#include "physics/compiled_world.hpp"
#include "physics/navigation/ground_planner.hpp"
#include "physics/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <utility>

namespace hemuro::physics {

namespace {

// Whether every edge of the mesh is shared by exactly two triangles (kept per mesh for the process).
bool closed(const TriangleMesh& mesh) {
  static std::mutex mutex;
  static std::map<const TriangleMesh*, bool> known;
  {
    std::lock_guard lock(mutex);
    if (auto found = known.find(&mesh); found != known.end()) return found->second;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  const bool watertight = !edges.empty() && std::all_of(edges.begin(), edges.end(), [](const auto& e) { return e.second == 2; });
  std::lock_guard lock(mutex);
  return known[&mesh] = watertight;
}

// Whether `point` lies inside the closed mesh of `shape`: an odd number of triangles crossed by a ray from it,
// for each of three rays (slightly tilted, so that they miss edges).
bool inside_closed_mesh(const Shape& shape, const Vec3& point) {
  if (!closed(*shape.mesh)) return false;
  const Eigen::Vector3d local = shape.pose.inverse() * point;
  const auto& v = shape.mesh->vertices;
  for (const Eigen::Vector3d& ray : {Eigen::Vector3d(1.0, 1.3e-3, 2.9e-3), Eigen::Vector3d(-2.1e-3, 1.0, 1.7e-3),
                                      Eigen::Vector3d(1.1e-3, -3.1e-3, 1.0)}) {
    const Eigen::Vector3d dir = ray.normalized();
    int crossings = 0;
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
    if (crossings % 2 == 0) return false;
  }
  return true;
}

// The first shape in the slab that comes within `reach` of `at`, for the message.
std::string nearest_shape(const StaticWorld& world, const Vec2& at, double reach, double z_min, double z_max) {
  for (const Shape& shape : world.shapes) {
    const Eigen::AlignedBox3d b = shape_bounds(shape);
    if (b.isEmpty() || b.max().z() < z_min || b.min().z() > z_max) continue;
    const Vec2 nearest = at.cwiseMax(b.min().head<2>()).cwiseMin(b.max().head<2>());
    if ((nearest - at).norm() < reach) return shape.origin;
  }
  return "geometry";
}

} // namespace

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

  // The robot's map, as the Bullet backend's ground planner builds it (and keeps in `world`).
  GroundPlanner planner(world, GroundPlannerOptions{options.grid_resolution, options.floor_clearance,
                                                    options.planning_margin});
  const Footprint footprint = body.footprint.empty() ? Footprint::circle(body.radius) : Footprint::hull(body.footprint);
  const double height = std::max(body.height, robot_top(body, options.floor_clearance));
  const auto map_id = planner.map_for(footprint, height, p.z());
  if (!planner.has_obstacles(map_id)) return "";
  const GroundMap& map = planner.footprint_map(map_id);
  const OccupancyGrid& grid = *map.obstacles;
  const Vec2 at = p.head<2>();
  const Cell cell = grid.cell_of(at);
  if (!grid.contains(cell))
    return fmt::format("starts at ({:.2f}, {:.2f}), outside the world's occupancy grid", at.x(), at.y());
  const double z_min = p.z() + options.floor_clearance, z_max = p.z() + height;
  // The footprint at the start heading over an occupied cell.
  const bool polygon = !map.round();
  const bool overlaps = polygon ? !footprint_clear(map.footprint, grid, *map.counts, at, start.yaw, 0.0)
                                : (*map.distance)[grid.index(cell)] < footprint.radius;
  if (overlaps)
    return fmt::format("starts at ({:.2f}, {:.2f}) inside an obstacle: {} overlaps its footprint ({}), {:.2f} m from "
                       "its centre",
                       at.x(), at.y(), nearest_shape(world->world(), at, footprint.radius, z_min, z_max),
                       polygon ? fmt::format("a {}-sided polygon at heading {:.2f} rad", map.footprint.polygon.size(),
                                             start.yaw)
                               : fmt::format("a circle of {:.2f} m", footprint.radius),
                       (*map.distance)[grid.index(cell)]);
  // The planner leaves a start too near the geometry by the nearest free cell within its reach.
  if (!map.free_within(map.blocked.cell_of(at), map.start_reach()))
    return fmt::format("starts at ({:.2f}, {:.2f}), boxed in by obstacles: no free cell for the ground planner within "
                       "{:.2f} m",
                       at.x(), at.y(), map.start_reach());
  const Vec3 centre(at.x(), at.y(), (z_min + z_max) / 2);
  for (const Shape& shape : world->world().shapes)
    if (shape.kind == ShapeKind::mesh && shape.mesh && shape_bounds(shape).contains(centre) &&
        inside_closed_mesh(shape, centre))
      return fmt::format("starts at ({:.2f}, {:.2f}) inside an obstacle: within the closed mesh of {}", at.x(), at.y(),
                         shape.origin);
  return "";
}

} // namespace hemuro::physics
