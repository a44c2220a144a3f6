#include "physics/navigation/footprint.hpp"

#include "physics/planar_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hemuro::physics {
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 1e-18 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Where the line y = `y` enters and leaves the polygon grown by `margin` (its Minkowski sum with a disc: convex, so
// the crossing is one stretch whose ends lie on a grown edge or on a circle about a vertex). False: it misses it.
bool row_span(const std::vector<Vec2>& polygon, double margin, double y, double& low, double& high) {
  low = std::numeric_limits<double>::infinity();
  high = -low;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = polygon[i];
    const double dy = y - v.y();
    if (std::abs(dy) <= margin) {
      const double dx = std::sqrt(margin * margin - dy * dy);
      low = std::min(low, v.x() - dx);
      high = std::max(high, v.x() + dx);
    }
    const Vec2& w = polygon[(i + 1) % n];
    const Vec2 edge = w - v;
    const double length = edge.norm();
    if (length < 1e-12) continue;
    const Vec2 out = Vec2(edge.y(), -edge.x()) * (margin / length); // outward for a counter-clockwise polygon
    const Vec2 a = v + out, b = w + out;
    if ((a.y() - y) * (b.y() - y) > 0.0 || std::abs(b.y() - a.y()) < 1e-12) continue;
    const double x = a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
    low = std::min(low, x);
    high = std::max(high, x);
  }
  return low <= high;
}

} // namespace

Footprint Footprint::circle(double radius) {
  Footprint f;
  f.radius = f.inscribed = radius;
  return f;
}

Footprint Footprint::hull(std::vector<Vec2> points) {
  double farthest = 0.0;
  for (const Vec2& p : points) farthest = std::max(farthest, p.norm());
  std::vector<Vec2> hull = planar_hull(std::move(points));
  if (hull.size() < 3) return circle(farthest);
  Footprint f;
  f.polygon = std::move(hull);
  f.radius = farthest;
  bool inside = true;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.polygon.size(); ++i) {
    const Vec2& a = f.polygon[i];
    const Vec2& b = f.polygon[(i + 1) % f.polygon.size()];
    inside = inside && cross(a, b, Vec2::Zero()) >= 0.0;
    nearest = std::min(nearest, segment_distance(Vec2::Zero(), a, b));
  }
  f.inscribed = inside ? nearest : 0.0; // a pose outside its own footprint: no heading-free disc about it
  return f;
}

std::vector<Vec2> Footprint::placed(const Vec2& centre, double heading) const {
  const double c = std::cos(heading), s = std::sin(heading);
  std::vector<Vec2> out;
  out.reserve(polygon.size());
  for (const Vec2& p : polygon) out.emplace_back(centre.x() + c * p.x() - s * p.y(), centre.y() + s * p.x() + c * p.y());
  return out;
}

RowCounts::RowCounts(const OccupancyGrid& grid)
  : width_(grid.width()), height_(grid.height()), sums_(static_cast<std::size_t>(width_ + 1) * height_, 0) {
  for (int y = 0; y < height_; ++y) {
    std::uint16_t* row = sums_.data() + static_cast<std::size_t>(y) * (width_ + 1);
    const std::uint8_t* cells = grid.cells().data() + static_cast<std::size_t>(y) * width_;
    for (int x = 0; x < width_; ++x) row[x + 1] = static_cast<std::uint16_t>(row[x] + cells[x]);
  }
}

std::uint32_t RowCounts::occupied(int row, int first, int last) const {
  if (row < 0 || row >= height_) return 0;
  first = std::max(first, 0);
  last = std::min(last, width_ - 1);
  if (first > last) return 0;
  const std::uint16_t* sums = sums_.data() + static_cast<std::size_t>(row) * (width_ + 1);
  return static_cast<std::uint16_t>(sums[last + 1] - sums[first]);
}

bool footprint_clear(const Footprint& footprint, const OccupancyGrid& grid, const RowCounts& counts,
                     const Vec2& centre, double heading, double margin) {
  const double resolution = grid.resolution();
  const Vec2& origin = grid.origin();
  if (footprint.round()) {
    // Every cell centre within radius + margin.
    const double reach = footprint.radius + margin;
    const int first_row = static_cast<int>(std::ceil((centre.y() - reach - origin.y()) / resolution - 0.5));
    const int last_row = static_cast<int>(std::floor((centre.y() + reach - origin.y()) / resolution - 0.5));
    for (int row = first_row; row <= last_row; ++row) {
      const double dy = origin.y() + (row + 0.5) * resolution - centre.y();
      const double dx = std::sqrt(std::max(0.0, reach * reach - dy * dy));
      const int first = static_cast<int>(std::ceil((centre.x() - dx - origin.x()) / resolution - 0.5));
      const int last = static_cast<int>(std::floor((centre.x() + dx - origin.x()) / resolution - 0.5));
      if (counts.occupied(row, first, last) > 0) return false;
    }
    return true;
  }
  const std::vector<Vec2> polygon = footprint.placed(centre, heading);
  double y_low = polygon[0].y(), y_high = polygon[0].y();
  for (const Vec2& p : polygon) {
    y_low = std::min(y_low, p.y());
    y_high = std::max(y_high, p.y());
  }
  const int first_row = static_cast<int>(std::ceil((y_low - margin - origin.y()) / resolution - 0.5));
  const int last_row = static_cast<int>(std::floor((y_high + margin - origin.y()) / resolution - 0.5));
  for (int row = first_row; row <= last_row; ++row) {
    double low, high;
    if (!row_span(polygon, margin, origin.y() + (row + 0.5) * resolution, low, high)) continue;
    const int first = static_cast<int>(std::ceil((low - origin.x()) / resolution - 0.5));
    const int last = static_cast<int>(std::floor((high - origin.x()) / resolution - 0.5));
    if (counts.occupied(row, first, last) > 0) return false;
  }
  return true;
}

} // namespace hemuro::physics
