#pragma once
// A plain 2-D check of a loaded StaticWorld, independent of the simulation's
// planner: every mesh triangle is clipped to a height slab and projected onto
// the floor; cells closer than a robot's radius to any projection are blocked.

#include "physics/static_world.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hemuro::physics::test {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

// The parts of every mesh triangle between heights z0 and z1, seen from above.
inline std::vector<Polygon> floor_projections(const StaticWorld& world, double z0, double z1) {
  std::vector<Polygon> out;
  for (const auto& shape : world.shapes) {
    if (shape.kind == ShapeKind::plane) continue;
    if (shape.kind != ShapeKind::mesh) throw std::runtime_error("floor_projections handles meshes only");
    for (const auto& t : shape.mesh->triangles) {
      std::vector<Vec3> poly;
      for (auto i : t) poly.push_back(shape.pose * shape.mesh->vertices[i].cast<double>());
      for (const auto& [level, keep_above] : {std::pair{z0, true}, std::pair{z1, false}}) {
        std::vector<Vec3> clipped;
        for (std::size_t k = 0; k < poly.size(); ++k) {
          const Vec3& a = poly[k];
          const Vec3& b = poly[(k + 1) % poly.size()];
          const bool in_a = keep_above ? a.z() >= level : a.z() <= level;
          const bool in_b = keep_above ? b.z() >= level : b.z() <= level;
          if (in_a) clipped.push_back(a);
          if (in_a != in_b) clipped.push_back(a + (b - a) * ((level - a.z()) / (b.z() - a.z())));
        }
        poly = std::move(clipped);
        if (poly.empty()) break;
      }
      if (poly.empty()) continue;
      Polygon flat;
      for (const auto& p : poly) flat.push_back(p.head<2>());
      out.push_back(std::move(flat));
    }
  }
  return out;
}

inline double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Planar distance from p to a convex polygon (0 inside).
inline double polygon_distance(const Vec2& p, const Polygon& poly) {
  double d = std::numeric_limits<double>::infinity();
  bool all_left = true, all_right = true;
  double area = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % poly.size()];
    d = std::min(d, segment_distance(p, a, b));
    const double side = cross(b - a, p - a);
    all_left = all_left && side >= 0;
    all_right = all_right && side <= 0;
    area += cross(a, b);
  }
  if (std::abs(area) > 1e-12 && (all_left || all_right)) return 0.0;
  return d;
}

inline double clearance(const std::vector<Polygon>& projections, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& poly : projections) d = std::min(d, polygon_distance(p, poly));
  return d;
}

class FloorRaster {
public:
  FloorRaster(const std::vector<Polygon>& projections, const Eigen::AlignedBox2d& area, double cell, double radius)
    : area_(area), cell_(cell) {
    nx_ = static_cast<int>(std::ceil(area.sizes().x() / cell));
    ny_ = static_cast<int>(std::ceil(area.sizes().y() / cell));
    blocked_.assign(static_cast<std::size_t>(nx_) * ny_, false);
    for (const auto& poly : projections) {
      Eigen::AlignedBox2d box;
      for (const auto& p : poly) box.extend(p);
      const int i0 = std::max(0, index(box.min().x() - radius, area.min().x()) - 1);
      const int i1 = std::min(nx_ - 1, index(box.max().x() + radius, area.min().x()) + 1);
      const int j0 = std::max(0, index(box.min().y() - radius, area.min().y()) - 1);
      const int j1 = std::min(ny_ - 1, index(box.max().y() + radius, area.min().y()) + 1);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i)
          if (!blocked_[at(i, j)] && polygon_distance(centre(i, j), poly) < radius) blocked_[at(i, j)] = true;
    }
  }

  bool blocked(const Vec2& p) const { return blocked_[at(p)]; }

  // Cells reachable from `from` through free cells (4-connected).
  std::vector<bool> reachable_from(const Vec2& from) const {
    std::vector<bool> seen(blocked_.size(), false);
    if (blocked(from)) return seen;
    std::deque<std::size_t> open{at(from)};
    seen[at(from)] = true;
    while (!open.empty()) {
      const std::size_t c = open.front();
      open.pop_front();
      const int i = static_cast<int>(c % nx_), j = static_cast<int>(c / nx_);
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const std::size_t n = at(a, b);
        if (!seen[n] && !blocked_[n]) {
          seen[n] = true;
          open.push_back(n);
        }
      }
    }
    return seen;
  }

  std::size_t at(const Vec2& p) const {
    return at(std::clamp(index(p.x(), area_.min().x()), 0, nx_ - 1), std::clamp(index(p.y(), area_.min().y()), 0, ny_ - 1));
  }

private:
  int index(double v, double origin) const { return static_cast<int>(std::floor((v - origin) / cell_)); }
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
  Vec2 centre(int i, int j) const { return area_.min() + Vec2((i + 0.5) * cell_, (j + 0.5) * cell_); }

  Eigen::AlignedBox2d area_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<bool> blocked_;
};

// Highest point of mesh geometry straight below or above p (non-vertical triangles) [m]; -inf when none.
inline double top_at(const StaticWorld& world, const Vec2& p) {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& shape : world.shapes) {
    if (shape.kind != ShapeKind::mesh) continue;
    for (const auto& t : shape.mesh->triangles) {
      const Vec3 a = shape.pose * shape.mesh->vertices[t[0]].cast<double>();
      const Vec3 b = shape.pose * shape.mesh->vertices[t[1]].cast<double>();
      const Vec3 c = shape.pose * shape.mesh->vertices[t[2]].cast<double>();
      const double area = cross(b.head<2>() - a.head<2>(), c.head<2>() - a.head<2>());
      if (std::abs(area) < 1e-12) continue;
      const double u = cross(b.head<2>() - p, c.head<2>() - p) / area;
      const double v = cross(c.head<2>() - p, a.head<2>() - p) / area;
      const double w = 1 - u - v;
      if (u < 0 || v < 0 || w < 0) continue;
      top = std::max(top, u * a.z() + v * b.z() + w * c.z());
    }
  }
  return top;
}

} // namespace hemuro::physics::test
