#include "physics/assets/shape_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace hemuro::physics {

namespace {

constexpr int rim_points = 64;

// Points whose convex hull contains the shape (in the shape frame); a cylinder's
// rims are circumscribed polygons. Not used for spheres, which have exact formulas.
std::vector<Vec3> hull_points(const Shape& shape) {
  std::vector<Vec3> points;
  switch (shape.kind) {
  case ShapeKind::box: {
    const Vec3 h = shape.size / 2;
    for (int i = 0; i < 8; ++i)
      points.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
    break;
  }
  case ShapeKind::cylinder: {
    const double r = shape.size.x() / std::cos(std::numbers::pi / rim_points), h = shape.size.z() / 2;
    for (int i = 0; i < rim_points; ++i) {
      const double a = 2 * std::numbers::pi * i / rim_points;
      points.emplace_back(r * std::cos(a), r * std::sin(a), h);
      points.emplace_back(r * std::cos(a), r * std::sin(a), -h);
    }
    break;
  }
  case ShapeKind::mesh:
    if (shape.mesh)
      for (const auto& v : shape.mesh->vertices) points.push_back(v.cast<double>());
    break;
  case ShapeKind::sphere:
  case ShapeKind::plane: break;
  }
  return points;
}

} // namespace

Eigen::AlignedBox3d shape_bounds(const Shape& shape, const Eigen::Isometry3d& frame) {
  const Eigen::Isometry3d placed = frame * shape.pose;
  Eigen::AlignedBox3d box;
  switch (shape.kind) {
  case ShapeKind::plane: return box;
  case ShapeKind::sphere: {
    const Vec3 r = Vec3::Constant(shape.size.x());
    box.extend(placed.translation() - r);
    box.extend(placed.translation() + r);
    return box;
  }
  case ShapeKind::cylinder: {
    // Exact: half-length along the axis plus the rim's reach across it.
    const Vec3 axis = placed.linear().col(2);
    const double r = shape.size.x(), h = shape.size.z() / 2;
    Vec3 half;
    for (int i = 0; i < 3; ++i)
      half[i] = h * std::abs(axis[i]) + r * std::sqrt(std::max(0.0, 1 - axis[i] * axis[i]));
    box.extend(placed.translation() - half);
    box.extend(placed.translation() + half);
    return box;
  }
  case ShapeKind::box:
  case ShapeKind::mesh:
    for (const auto& p : hull_points(shape)) box.extend(placed * p);
    return box;
  }
  return box;
}

double planar_reach(const Shape& shape, const Eigen::Isometry3d& frame) {
  const Eigen::Isometry3d placed = frame * shape.pose;
  if (shape.kind == ShapeKind::plane) return 0;
  if (shape.kind == ShapeKind::sphere) return placed.translation().head<2>().norm() + shape.size.x();
  double reach = 0;
  for (const auto& p : hull_points(shape)) reach = std::max(reach, (placed * p).head<2>().norm());
  return reach;
}

void planar_points(const Shape& shape, std::vector<Eigen::Vector2d>& out, const Eigen::Isometry3d& frame) {
  const Eigen::Isometry3d placed = frame * shape.pose;
  if (shape.kind == ShapeKind::plane) return;
  if (shape.kind == ShapeKind::sphere) {
    const double r = shape.size.x() / std::cos(std::numbers::pi / rim_points);
    for (int i = 0; i < rim_points; ++i) {
      const double a = 2 * std::numbers::pi * i / rim_points;
      out.emplace_back(placed.translation().head<2>() + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return;
  }
  for (const auto& p : hull_points(shape)) out.push_back((placed * p).head<2>());
}

double reach_from(const Shape& shape, const Vec3& centre, const Eigen::Isometry3d& frame) {
  const Eigen::Isometry3d placed = frame * shape.pose;
  if (shape.kind == ShapeKind::plane) return 0;
  if (shape.kind == ShapeKind::sphere) return (placed.translation() - centre).norm() + shape.size.x();
  double reach = 0;
  for (const auto& p : hull_points(shape)) reach = std::max(reach, (placed * p - centre).norm());
  return reach;
}

} // namespace hemuro::physics
