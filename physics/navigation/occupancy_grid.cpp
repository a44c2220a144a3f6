#include "physics/navigation/occupancy_grid.hpp"

#include "physics/planar_hull.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace hemuro::physics {
namespace {

constexpr double kEdgeEpsilon = 1e-7;          // [cells] a polygon touching a cell's edge does not occupy it
constexpr int kRoundSides = 32;                // sides of the polygon that circumscribes a cylinder or sphere
constexpr std::size_t kMaxCells = 64u << 20;   // beyond it the resolution is coarsened

struct Polytope {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 2>> edges;
};

Polytope box_polytope(const Shape& shape) {
  Polytope polytope;
  const Vec3 half = shape.size / 2.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(), (i & 4 ? 1 : -1) * half.z());
    polytope.vertices.push_back(shape.pose * corner);
  }
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) polytope.edges.push_back({i, i | bit});
  return polytope;
}

// A prism that contains the cylinder (its polygon circumscribes the circle).
Polytope cylinder_polytope(const Shape& shape) {
  Polytope polytope;
  const double radius = shape.size.x() / std::cos(std::numbers::pi / kRoundSides);
  const double half_length = shape.size.z() / 2.0;
  for (int end = 0; end < 2; ++end) {
    for (int i = 0; i < kRoundSides; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kRoundSides;
      polytope.vertices.push_back(shape.pose * Vec3(radius * std::cos(angle), radius * std::sin(angle),
                                                    end ? half_length : -half_length));
    }
  }
  for (int i = 0; i < kRoundSides; ++i) {
    const int next = (i + 1) % kRoundSides;
    polytope.edges.push_back({i, next});
    polytope.edges.push_back({kRoundSides + i, kRoundSides + next});
    polytope.edges.push_back({i, kRoundSides + i});
  }
  return polytope;
}

// Points of the polytope inside the slab: its vertices there and its edges' crossings of the slab's planes.
void slab_points(const Polytope& polytope, double z_min, double z_max, std::vector<Vec2>& out) {
  out.clear();
  for (const Vec3& v : polytope.vertices)
    if (v.z() >= z_min && v.z() <= z_max) out.emplace_back(v.x(), v.y());
  for (const auto& edge : polytope.edges) {
    const Vec3& a = polytope.vertices[edge[0]];
    const Vec3& b = polytope.vertices[edge[1]];
    for (double z : {z_min, z_max}) {
      if ((a.z() - z) * (b.z() - z) < 0.0) {
        const double t = (z - a.z()) / (b.z() - a.z());
        const Vec3 p = a + t * (b - a);
        out.emplace_back(p.x(), p.y());
      }
    }
  }
}

// Sutherland-Hodgman against z >= z_min and z <= z_max.
void clip_to_slab(const std::array<Vec3, 3>& triangle, double z_min, double z_max, std::vector<Vec3>& work,
                  std::vector<Vec3>& out) {
  out.assign(triangle.begin(), triangle.end());
  for (int side = 0; side < 2; ++side) {
    work.swap(out);
    out.clear();
    auto inside = [&](const Vec3& p) { return side == 0 ? p.z() >= z_min : p.z() <= z_max; };
    const double plane = side == 0 ? z_min : z_max;
    for (std::size_t i = 0; i < work.size(); ++i) {
      const Vec3& a = work[i];
      const Vec3& b = work[(i + 1) % work.size()];
      const bool a_in = inside(a);
      const bool b_in = inside(b);
      if (a_in) out.push_back(a);
      if (a_in != b_in) out.push_back(a + (b - a) * ((plane - a.z()) / (b.z() - a.z())));
    }
    if (out.empty()) return;
  }
}

void extend_bounds(const Shape& shape, Eigen::AlignedBox2d& bounds) {
  switch (shape.kind) {
  case ShapeKind::box:
    for (const Vec3& v : box_polytope(shape).vertices) bounds.extend(v.head<2>());
    break;
  case ShapeKind::cylinder:
    for (const Vec3& v : cylinder_polytope(shape).vertices) bounds.extend(v.head<2>());
    break;
  case ShapeKind::sphere: {
    const Vec2 centre = shape.pose.translation().head<2>();
    bounds.extend(centre - Vec2::Constant(shape.size.x()));
    bounds.extend(centre + Vec2::Constant(shape.size.x()));
    break;
  }
  case ShapeKind::mesh:
    if (shape.mesh)
      for (const Eigen::Vector3f& v : shape.mesh->vertices) bounds.extend((shape.pose * v.cast<double>()).head<2>());
    break;
  case ShapeKind::plane:
    break;
  }
}

} // namespace

OccupancyGrid::OccupancyGrid(const Vec2& origin, double resolution, int width, int height)
  : origin_(origin), resolution_(resolution), width_(std::max(width, 0)), height_(std::max(height, 0)),
    cells_(static_cast<std::size_t>(width_) * height_, 0) {}

Cell OccupancyGrid::cell_of(const Vec2& point) const {
  const Vec2 local = (point - origin_) / resolution_;
  return Cell(static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y())));
}

Vec2 OccupancyGrid::centre(const Cell& cell) const {
  return origin_ + (cell.cast<double>() + Vec2::Constant(0.5)) * resolution_;
}

std::size_t OccupancyGrid::occupied_count() const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), std::uint8_t{1}));
}

void OccupancyGrid::fill_convex(const std::vector<Vec2>& polygon) {
  if (polygon.empty() || cells_.empty()) return;
  double y_low = polygon[0].y(), y_high = polygon[0].y();
  for (const Vec2& p : polygon) {
    y_low = std::min(y_low, p.y());
    y_high = std::max(y_high, p.y());
  }
  const auto to_cells_y = [&](double y) { return (y - origin_.y()) / resolution_; };
  int row_first = static_cast<int>(std::floor(to_cells_y(y_low) + kEdgeEpsilon));
  int row_last = std::max(row_first, static_cast<int>(std::floor(to_cells_y(y_high) - kEdgeEpsilon)));
  row_first = std::max(row_first, 0);
  row_last = std::min(row_last, height_ - 1);
  const std::size_t n = polygon.size();
  for (int row = row_first; row <= row_last; ++row) {
    const double strip_low = origin_.y() + row * resolution_;
    const double strip_high = strip_low + resolution_;
    double x_low = std::numeric_limits<double>::infinity();
    double x_high = -x_low;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = polygon[i];
      const Vec2& b = polygon[(i + 1) % n];
      if (std::max(a.y(), b.y()) < strip_low || std::min(a.y(), b.y()) > strip_high) continue;
      const double dy = b.y() - a.y();
      double t0 = 0.0, t1 = 1.0;
      if (std::abs(dy) > 1e-15) {
        t0 = std::clamp((strip_low - a.y()) / dy, 0.0, 1.0);
        t1 = std::clamp((strip_high - a.y()) / dy, 0.0, 1.0);
      }
      for (double t : {t0, t1}) {
        const double x = a.x() + t * (b.x() - a.x());
        x_low = std::min(x_low, x);
        x_high = std::max(x_high, x);
      }
    }
    if (!(x_low <= x_high)) continue;
    int column_first = static_cast<int>(std::floor((x_low - origin_.x()) / resolution_ + kEdgeEpsilon));
    int column_last = std::max(column_first, static_cast<int>(std::floor((x_high - origin_.x()) / resolution_ - kEdgeEpsilon)));
    column_first = std::max(column_first, 0);
    column_last = std::min(column_last, width_ - 1);
    if (column_first > column_last) continue;
    std::uint8_t* row_cells = cells_.data() + static_cast<std::size_t>(row) * width_;
    std::fill(row_cells + column_first, row_cells + column_last + 1, std::uint8_t{1});
  }
}

OccupancyGrid rasterise_slab(const StaticWorld& world, const SlabRaster& slab) {
  Eigen::AlignedBox2d bounds;
  if (!world.extent.isEmpty()) {
    bounds.extend(world.extent.min().head<2>());
    bounds.extend(world.extent.max().head<2>());
  }
  for (const Shape& shape : world.shapes) extend_bounds(shape, bounds);
  if (bounds.isEmpty()) return OccupancyGrid(Vec2::Zero(), slab.resolution, 0, 0);

  double resolution = slab.resolution;
  const Vec2 span = bounds.sizes() + Vec2::Constant(2.0 * slab.padding);
  const double cells = (span.x() / resolution) * (span.y() / resolution);
  if (cells > static_cast<double>(kMaxCells)) {
    resolution *= std::sqrt(cells / static_cast<double>(kMaxCells));
    spdlog::warn("occupancy grid of '{}': {:.0f} x {:.0f} m at {} m is too large, using {:.3f} m cells", world.name,
                 span.x(), span.y(), slab.resolution, resolution);
  }
  const Vec2 origin = bounds.min() - Vec2::Constant(slab.padding);
  OccupancyGrid grid(origin, resolution, static_cast<int>(std::ceil(span.x() / resolution - 1e-9)),
                     static_cast<int>(std::ceil(span.y() / resolution - 1e-9)));

  std::vector<Vec2> points;
  std::vector<Vec3> clipped, work;
  for (const Shape& shape : world.shapes) {
    switch (shape.kind) {
    case ShapeKind::box:
    case ShapeKind::cylinder:
      slab_points(shape.kind == ShapeKind::box ? box_polytope(shape) : cylinder_polytope(shape), slab.z_min, slab.z_max,
                  points);
      if (!points.empty()) grid.fill_convex(planar_hull(points));
      break;
    case ShapeKind::sphere: {
      const Vec3 centre = shape.pose.translation();
      const double dz = std::max({0.0, slab.z_min - centre.z(), centre.z() - slab.z_max});
      const double radius = shape.size.x();
      if (dz >= radius) break;
      const double section = std::sqrt(radius * radius - dz * dz) / std::cos(std::numbers::pi / kRoundSides);
      points.clear();
      for (int i = 0; i < kRoundSides; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / kRoundSides;
        points.emplace_back(centre.x() + section * std::cos(angle), centre.y() + section * std::sin(angle));
      }
      grid.fill_convex(points);
      break;
    }
    case ShapeKind::mesh: {
      if (!shape.mesh) break;
      const TriangleMesh& mesh = *shape.mesh;
      for (const auto& triangle : mesh.triangles) {
        const std::array<Vec3, 3> corners{shape.pose * mesh.vertices[triangle[0]].cast<double>(),
                                          shape.pose * mesh.vertices[triangle[1]].cast<double>(),
                                          shape.pose * mesh.vertices[triangle[2]].cast<double>()};
        const double low = std::min({corners[0].z(), corners[1].z(), corners[2].z()});
        const double high = std::max({corners[0].z(), corners[1].z(), corners[2].z()});
        if (high < slab.z_min || low > slab.z_max) continue;
        clip_to_slab(corners, slab.z_min, slab.z_max, work, clipped);
        if (clipped.empty()) continue;
        points.clear();
        for (const Vec3& p : clipped) points.emplace_back(p.x(), p.y());
        grid.fill_convex(points);
      }
      break;
    }
    case ShapeKind::plane:
      break;
    }
  }
  return grid;
}

std::vector<float> obstacle_distance(const OccupancyGrid& grid) {
  const int width = grid.width();
  const int height = grid.height();
  const double inf = 1e20;
  std::vector<double> squared(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) squared[i] = grid.occupied(i) ? 0.0 : inf;

  // Felzenszwalb & Huttenlocher: 1-D squared distance transform, first along x, then along y.
  const int longest = std::max(width, height);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  auto transform = [&](int n) {
    int k = 0;
    v[0] = 0;
    z[0] = -inf;
    z[1] = inf;
    for (int q = 1; q < n; ++q) {
      double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      while (s <= z[k]) {
        --k;
        s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = inf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z[k + 1] < q) ++k;
      d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
    }
  };
  for (int y = 0; y < height; ++y) {
    double* row = squared.data() + static_cast<std::size_t>(y) * width;
    std::copy(row, row + width, f.begin());
    transform(width);
    std::copy(d.begin(), d.begin() + width, row);
  }
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = squared[static_cast<std::size_t>(y) * width + x];
    transform(height);
    for (int y = 0; y < height; ++y) squared[static_cast<std::size_t>(y) * width + x] = d[y];
  }
  std::vector<float> distance(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i)
    distance[i] = squared[i] >= inf * 0.5 ? std::numeric_limits<float>::infinity()
                                          : static_cast<float>(std::sqrt(squared[i]) * grid.resolution());
  return distance;
}

OccupancyGrid inflate(const OccupancyGrid& grid, const std::vector<float>& distance, double radius) {
  OccupancyGrid inflated(grid.origin(), grid.resolution(), grid.width(), grid.height());
  for (std::size_t i = 0; i < grid.size(); ++i) inflated.set(i, distance[i] < radius);
  return inflated;
}

} // namespace hemuro::physics
