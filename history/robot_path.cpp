#include "history/robot_path.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace hemuro::history {

namespace {

double distance_to_segment(const planning::Position& p, const planning::Position& a, const planning::Position& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, dz = b.z - a.z;
  const double length2 = dx * dx + dy * dy + dz * dz;
  double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy + (p.z - a.z) * dz) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return planning::distance(p, {a.x + t * dx, a.y + t * dy, a.z + t * dz});
}

// Ramer-Douglas-Peucker over points[first..last], marking the points to keep.
void keep_corners(const std::vector<planning::Position>& points, std::size_t first, std::size_t last,
                  std::vector<bool>& keep) {
  if (last <= first + 1) return;
  std::size_t farthest = first;
  double worst = 0.0;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = distance_to_segment(points[i], points[first], points[last]);
    if (d > worst) worst = d, farthest = i;
  }
  if (worst <= path_tolerance) return;
  keep[farthest] = true;
  keep_corners(points, first, farthest, keep);
  keep_corners(points, farthest, last, keep);
}

double centimetres(double v) { return std::round(v * 100.0) / 100.0; }

} // namespace

std::string path_detail(const std::vector<planning::Position>& points) {
  std::vector<bool> keep(points.size(), false);
  if (!points.empty()) keep.front() = keep.back() = true;
  if (points.size() > 2) keep_corners(points, 0, points.size() - 1, keep);
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) out.push_back({centimetres(points[i].x), centimetres(points[i].y), centimetres(points[i].z)});
  return out.dump();
}

std::optional<std::vector<planning::Position>> path_of_detail(std::string_view detail) {
  const auto j = nlohmann::json::parse(detail, nullptr, false);
  if (!j.is_array()) return std::nullopt;
  std::vector<planning::Position> points;
  for (const auto& p : j) {
    if (!p.is_array() || p.size() != 3) return std::nullopt;
    for (const auto& v : p)
      if (!v.is_number()) return std::nullopt;
    points.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  }
  return points;
}

} // namespace hemuro::history
