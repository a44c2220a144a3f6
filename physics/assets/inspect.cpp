#include "physics/inspect.hpp"

#include "physics/assets/shape_bounds.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>

namespace hemuro::physics {

namespace {

std::string kind_name(ShapeKind kind) {
  switch (kind) {
  case ShapeKind::box: return "box";
  case ShapeKind::cylinder: return "cylinder";
  case ShapeKind::sphere: return "sphere";
  case ShapeKind::plane: return "plane";
  case ShapeKind::mesh: return "mesh";
  }
  return "?";
}

// Rounded to the printed millimetre, so that -1e-17 prints as 0.000, not -0.000.
double mm(double v) { return std::abs(v) < 5e-4 ? 0.0 : v; }

std::string point(const Vec3& p) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", mm(p.x()), mm(p.y()), mm(p.z())); }

std::string box_text(const Eigen::AlignedBox3d& box) {
  if (box.isEmpty()) return "empty";
  const Vec3 size = box.sizes();
  return fmt::format("x {:.3f}..{:.3f}, y {:.3f}..{:.3f}, z {:.3f}..{:.3f} m (size {:.3f} x {:.3f} x {:.3f} m)",
                     mm(box.min().x()), mm(box.max().x()), mm(box.min().y()), mm(box.max().y()), mm(box.min().z()),
                     mm(box.max().z()), mm(size.x()), mm(size.y()), mm(size.z()));
}

std::string shape_text(const Shape& s) {
  const Vec3 at = s.pose.translation();
  switch (s.kind) {
  case ShapeKind::box:
    return fmt::format("box {:.3f} x {:.3f} x {:.3f} m at {}", s.size.x(), s.size.y(), s.size.z(), point(at));
  case ShapeKind::cylinder:
    return fmt::format("cylinder r {:.3f} m, length {:.3f} m at {}", s.size.x(), s.size.z(), point(at));
  case ShapeKind::sphere: return fmt::format("sphere r {:.3f} m at {}", s.size.x(), point(at));
  case ShapeKind::plane: return fmt::format("plane normal {}, offset {:.3f} m", point(s.size), s.plane_offset);
  case ShapeKind::mesh:
    return fmt::format("mesh {} triangles, bounds {}", s.mesh ? s.mesh->triangles.size() : 0,
                       box_text(shape_bounds(s)));
  }
  return "?";
}

std::size_t triangles(const Shape& s) { return s.kind == ShapeKind::mesh && s.mesh ? s.mesh->triangles.size() : 0; }

void append_warnings(std::string& out, const std::vector<std::string>& warnings) {
  out += fmt::format("warnings ({}):{}\n", warnings.size(), warnings.empty() ? " none" : "");
  for (const auto& w : warnings) out += "  - " + w + "\n";
}

} // namespace

std::string describe(const RobotGeometry& robot) {
  std::string out = fmt::format("robot '{}' ({})\n", robot.name, robot.source_file);
  out += fmt::format("root link: {}\n", robot.root_link);

  std::size_t shapes = 0, tris = 0;
  out += fmt::format("links ({}):\n", robot.links.size());
  for (const auto& link : robot.links) {
    out += fmt::format("  {}: mass {:.4g} kg, {} collision shape{}\n", link.name, link.mass, link.collisions.size(),
                       link.collisions.size() == 1 ? "" : "s");
    for (const auto& s : link.collisions) {
      out += "    " + shape_text(s) + "\n";
      ++shapes;
      tris += triangles(s);
    }
  }
  out += fmt::format("joints ({}):\n", robot.joints.size());
  for (const auto& j : robot.joints) out += fmt::format("  {}: {}, {} -> {}\n", j.name, j.type, j.parent, j.child);

  std::multimap<std::string, const JointGeometry*> children;
  for (const auto& j : robot.joints) children.emplace(j.parent, &j);
  out += "tree:\n";
  std::function<void(const std::string&, int)> tree = [&](const std::string& link, int depth) {
    auto [first, last] = children.equal_range(link);
    for (auto it = first; it != last; ++it) {
      out += fmt::format("{:{}}{} [{} {}]\n", "", 2 * depth + 2, it->second->child, it->second->type, it->second->name);
      if (depth < 64) tree(it->second->child, depth + 1);
    }
  };
  out += "  " + robot.root_link + "\n";
  tree(robot.root_link, 1);

  out += fmt::format("total mass: {:.4g} kg\n", robot.total_mass);
  out += fmt::format("collision shapes: {}, triangles: {}\n", shapes, tris);
  out += "extent (root-link frame): " + box_text(robot.extent) + "\n";
  out += fmt::format("footprint radius: {:.3f} m\n", robot.footprint_radius);
  if (!robot.footprint.empty()) {
    // The collision shapes' outline on the floor, which the ground planner keeps off the geometry.
    std::string corners;
    for (const auto& c : robot.footprint) corners += fmt::format("{}[{:.3f}, {:.3f}]", corners.empty() ? "" : ", ", c.x(), c.y());
    out += fmt::format("footprint: {} corners: {}\n", robot.footprint.size(), corners);
  }
  append_warnings(out, robot.warnings);
  return out;
}

std::string describe(const StaticWorld& world) {
  std::string out = fmt::format("world '{}' ({})\n", world.name, world.source_file.empty() ? "built in" : world.source_file);
  std::map<std::string, std::size_t> kinds;
  for (const auto& s : world.shapes) ++kinds[kind_name(s.kind)];
  std::string counts;
  for (const auto& [kind, n] : kinds) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", kind, n);
  out += fmt::format("shapes: {}{}\n", world.shapes.size(), counts.empty() ? "" : " (" + counts + ")");
  for (const auto& s : world.shapes) out += "  " + (s.origin.empty() ? "?" : s.origin) + ": " + shape_text(s) + "\n";
  out += fmt::format("triangles: {}\n", world.triangle_count());
  out += "extent: " + box_text(world.extent) + "\n";
  out += fmt::format("named positions ({}):\n", world.waypoints.size());
  for (const auto& [name, p] : world.waypoints) out += fmt::format("  {}: {}\n", name, point(p));
  append_warnings(out, world.warnings);
  return out;
}

} // namespace hemuro::physics
