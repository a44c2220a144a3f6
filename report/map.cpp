// The top-down map: the world's static geometry between the floor and head
// height, projected to the floor plane; named positions; stations; paths.

#include "report/charts.hpp"
#include "report/palette.hpp"
#include "report/svg.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace hemuro::report {

namespace {

using Vec2 = Eigen::Vector2d;

constexpr double floor_clearance = 0.05;  // [m] geometry lower than this is floor
constexpr double head_height = 2.0;      // [m] geometry higher than this is ceiling or out of reach

struct Bounds {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  bool empty() const { return x0 > x1; }
};

// 2-D convex hull (monotone chain), counter-clockwise.
std::vector<Vec2> hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  for (const auto& q : p) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Each shape's outline on the floor, in world metres.
std::vector<std::vector<Vec2>> footprints(const physics::StaticWorld& world, double floor_z) {
  std::vector<std::vector<Vec2>> out;
  auto in_slab = [&](double lo, double hi) { return hi > floor_z + floor_clearance && lo < floor_z + head_height; };
  for (const auto& shape : world.shapes) {
    switch (shape.kind) {
    case physics::ShapeKind::mesh: {
      if (!shape.mesh) break;
      std::vector<Eigen::Vector3d> v;
      v.reserve(shape.mesh->vertices.size());
      for (const auto& p : shape.mesh->vertices) v.push_back(shape.pose * p.cast<double>());
      for (const auto& t : shape.mesh->triangles) {
        const auto &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
        if (!in_slab(std::min({a.z(), b.z(), c.z()}), std::max({a.z(), b.z(), c.z()}))) continue;
        out.push_back({a.head<2>(), b.head<2>(), c.head<2>()});
      }
      break;
    }
    case physics::ShapeKind::box: {
      std::vector<Vec2> corners;
      double lo = 1e300, hi = -1e300;
      for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d local{(i & 1 ? 0.5 : -0.5) * shape.size.x(), (i & 2 ? 0.5 : -0.5) * shape.size.y(),
                                    (i & 4 ? 0.5 : -0.5) * shape.size.z()};
        const Eigen::Vector3d w = shape.pose * local;
        corners.push_back(w.head<2>());
        lo = std::min(lo, w.z()), hi = std::max(hi, w.z());
      }
      if (in_slab(lo, hi)) out.push_back(hull(corners));
      break;
    }
    case physics::ShapeKind::cylinder:
    case physics::ShapeKind::sphere: {
      const Eigen::Vector3d c = shape.pose.translation();
      const double r = shape.size.x();
      const double half = shape.kind == physics::ShapeKind::sphere ? r : shape.size.z() / 2;
      if (!in_slab(c.z() - half, c.z() + half)) break;
      std::vector<Vec2> ring;
      for (int i = 0; i < 16; ++i)
        ring.push_back(c.head<2>() + r * Vec2{std::cos(i * M_PI / 8), std::sin(i * M_PI / 8)});
      out.push_back(ring);
      break;
    }
    case physics::ShapeKind::plane:
      break;
    }
  }
  return out;
}

// The cells (of density_cell pixels) that the fleet's paths cross, each as often as paths cross it.
template <class Px, class Py>
void draw_density(Svg& svg, const RunStory& story, const Bounds& b, double ppm, Px px, Py py) {
  constexpr double density_cell = 6.0;  // [px]
  const auto columns = static_cast<std::size_t>(std::ceil((b.x1 - b.x0) * ppm / density_cell)) + 1;
  std::map<std::size_t, std::size_t> crossed;  // cell -> paths' visits
  for (const auto& r : story.robots) {
    std::size_t last = static_cast<std::size_t>(-1);
    for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
      const double x0 = px(r.path[k].x), y0 = py(r.path[k].y), x1 = px(r.path[k + 1].x), y1 = py(r.path[k + 1].y);
      const int steps = std::max(1, static_cast<int>(std::ceil(std::hypot(x1 - x0, y1 - y0) / (density_cell / 2))));
      for (int s = 0; s <= steps; ++s) {
        const double f = static_cast<double>(s) / steps;
        const double x = x0 + f * (x1 - x0), y = y0 + f * (y1 - y0);
        if (x < 0 || y < 0) continue;
        const std::size_t cell = static_cast<std::size_t>(y / density_cell) * columns + static_cast<std::size_t>(x / density_cell);
        if (cell != last) ++crossed[cell];
        last = cell;
      }
    }
  }
  std::size_t most = 1;
  for (const auto& [cell, n] : crossed) most = std::max(most, n);
  // One path per shade (the visits' logarithm in density_levels steps): small, however many cells.
  constexpr int density_levels = 8;
  const std::string square = "h" + num(density_cell) + "v" + num(density_cell) + "h-" + num(density_cell) + "z";
  std::vector<std::string> paths(density_levels);
  std::vector<std::size_t> cells(density_levels, 0);
  for (const auto& [cell, n] : crossed) {
    const int level = std::min(density_levels - 1, static_cast<int>(density_levels * std::log1p(static_cast<double>(n)) /
                                                                      (std::log1p(static_cast<double>(most)) + 1e-9)));
    paths[level] += "M" + num(static_cast<double>(cell % columns) * density_cell) + " " +
                    num(static_cast<double>(cell / columns) * density_cell) + square;
    ++cells[level];
  }
  svg.open("g", {{"class", "density"}, {"data-cells", std::to_string(crossed.size())}, {"data-most", std::to_string(most)}});
  for (int level = 0; level < density_levels; ++level) {
    if (paths[level].empty()) continue;
    svg.element("path", {{"class", "density"}, {"data-level", std::to_string(level)}, {"data-cells", std::to_string(cells[level])},
                         {"d", paths[level]}, {"fill", colours::completed},
                         {"fill-opacity", num(0.12 + 0.88 * (level + 1) / density_levels)}});
  }
  svg.close("g");
}

} // namespace

std::string map_svg(const RunStory& story, const physics::StaticWorld& world, const config::Scenario& scenario,
                    PathStyle style) {
  // The region where things happen: named positions, stations, paths, with a margin.
  Bounds b;
  std::map<std::string, planning::Position> positions;
  for (const auto& [name, p] : world.waypoints) positions[name] = {p.x(), p.y(), p.z()};
  for (const auto& [name, p] : scenario.positions) positions[name] = p;
  for (const auto& [name, p] : positions) b.add(p.x, p.y);
  for (const auto& st : scenario.stations) b.add(st.position.value.x, st.position.value.y);
  for (const auto& r : story.robots)
    for (const auto& p : r.path) b.add(p.x, p.y);
  if (b.empty()) b.add(0, 0);
  constexpr double margin = 2.0;  // [m]
  b.x0 -= margin, b.y0 -= margin, b.x1 += margin, b.y1 += margin;
  // The whole world when it is not much larger than that region (a long building stays cropped).
  if (!world.extent.isEmpty()) {
    const auto& lo = world.extent.min();
    const auto& hi = world.extent.max();
    if (hi.x() - lo.x() <= 1.6 * (b.x1 - b.x0) && hi.y() - lo.y() <= 1.6 * (b.y1 - b.y0)) {
      b.add(lo.x(), lo.y());
      b.add(hi.x(), hi.y());
    }
  }

  constexpr double max_w = 960, max_h = 760;
  const double ppm = std::min(max_w / (b.x1 - b.x0), max_h / (b.y1 - b.y0));  // pixels per metre
  const double w = (b.x1 - b.x0) * ppm, h = (b.y1 - b.y0) * ppm;
  auto px = [&](double x) { return (x - b.x0) * ppm; };
  auto py = [&](double y) { return (b.y1 - y) * ppm; };  // north up

  Svg svg(w, h + 24, "map");
  svg.rect(0, 0, w, h, {{"fill", "#fbfbf8"}, {"stroke", "#999"}});
  // The projection, for scripts that draw on the map (the dashboard): px = (x - x0) * ppm, py = (y1 - y) * ppm.
  auto exact = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return std::string(text);
  };
  svg.element("g", {{"class", "frame"}, {"data-x0", exact(b.x0)}, {"data-y1", exact(b.y1)}, {"data-ppm", exact(ppm)}});
  const double floor_z = world.extent.isEmpty() ? 0.0 : std::max(0.0, world.extent.min().z());
  std::string d;
  for (const auto& poly : footprints(world, floor_z)) {
    for (std::size_t i = 0; i < poly.size(); ++i) d += (i ? "L" : "M") + num(px(poly[i].x())) + " " + num(py(poly[i].y())) + " ";
    d += "Z ";
  }
  if (!d.empty())
    svg.element("path", {{"class", "geometry"}, {"d", d}, {"fill", "#c9c9c9"}, {"stroke", "#8a8a8a"},
                         {"stroke-width", "0.6"}, {"stroke-linejoin", "round"}});
  if (style == PathStyle::density) draw_density(svg, story, b, ppm, px, py);
  for (std::size_t i = 0; style == PathStyle::lines && i < story.robots.size(); ++i) {
    const auto& r = story.robots[i];
    if (r.path.empty()) continue;
    std::string points;
    for (const auto& p : r.path) points += num(px(p.x)) + "," + num(py(p.y)) + " ";
    svg.open("polyline", {{"class", "path"}, {"data-robot", r.name}, {"points", points}, {"fill", "none"},
                          {"stroke", colours::robot(i)}, {"stroke-width", "2"}, {"stroke-opacity", "0.75"}});
    svg.title(r.name + "'s path");
    svg.close("polyline");
    svg.element("circle", {{"cx", num(px(r.path.front().x))}, {"cy", num(py(r.path.front().y))}, {"r", "5"},
                           {"fill", colours::robot(i)}, {"class", "start"}, {"data-robot", r.name}});
  }
  for (const auto& st : scenario.stations) {
    svg.open("g", {{"class", "station"}, {"data-name", st.name}});
    svg.rect(px(st.position.value.x) - 6, py(st.position.value.y) - 6, 12, 12, {{"fill", colours::charging_frame}});
    svg.text(px(st.position.value.x) + 8, py(st.position.value.y) + 14, st.name, {{"fill", colours::charging_frame}, {"font-size", "11"}});
    svg.close("g");
  }
  for (const auto& [name, p] : positions) {
    const bool station = std::any_of(scenario.stations.begin(), scenario.stations.end(),
                                     [&](const config::StationSpec& st) { return st.name == name; });
    if (station) continue;  // drawn as a station
    svg.open("g", {{"class", "position"}, {"data-name", name}});
    svg.element("circle", {{"cx", num(px(p.x))}, {"cy", num(py(p.y))}, {"r", "3"}, {"fill", "#333"}});
    svg.text(px(p.x) + 5, py(p.y) - 4, name, {{"font-size", "11"}});
    svg.close("g");
  }
  // Scale bar: 5 m.
  svg.line(10, h + 14, 10 + 5 * ppm, h + 14, {{"stroke", "#333"}, {"stroke-width", "2"}});
  svg.text(14 + 5 * ppm, h + 18, "5 m");
  double lx = 40 + 5 * ppm;
  if (style == PathStyle::density)
    svg.text(lx, h + 16, std::to_string(story.robots.size()) + " robots' paths: the darker a cell, the more often robots drove through it");
  for (std::size_t i = 0; i < story.robots.size() && style == PathStyle::lines; ++i) {
    svg.rect(lx, h + 6, 12, 10, {{"fill", colours::robot(i)}});
    svg.text(lx + 16, h + 16, story.robots[i].name);
    lx += 30 + 7.0 * static_cast<double>(story.robots[i].name.size());
  }
  return svg.str();
}

} // namespace hemuro::report
