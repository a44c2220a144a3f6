#include "physics/navigation/ground_planner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <optional>

namespace hemuro::physics {
namespace {

constexpr std::size_t kEstimatesKept = 100000; // per generation of the estimate cache
constexpr std::size_t kAccessesKept = 256;     // road accesses per map, by start cell
constexpr std::size_t kFieldsHeld = 64;        // goal or road fields a run holds on to (the compiled world keeps more)
constexpr int kCorridorMargin = 8;             // [cells] a route may stray beyond the road's clusters

long millimetres(double metres) { return std::lround(metres * 1000.0); }

std::string no_path(const Vec2& from, const Vec2& to) {
  return fmt::format("no path from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f})", from.x(), from.y(), to.x(), to.y());
}

} // namespace

GroundPlanner::GroundPlanner(std::shared_ptr<const CompiledWorld> world, GroundPlannerOptions options)
  : world_(std::move(world)), options_(options) {}

GroundPlanner::MapId GroundPlanner::map_for(const Footprint& footprint, double height, double floor_z) {
  // A polygon plans with its circumscribed circle where that gets through, and with itself where not.
  std::vector<long> key{footprint.round() ? 0L : 1L, millimetres(footprint.radius), millimetres(height), millimetres(floor_z)};
  for (const Vec2& p : footprint.polygon) key.insert(key.end(), {millimetres(p.x()), millimetres(p.y())});
  if (auto found = map_ids_.find(key); found != map_ids_.end()) return found->second;

  SlabSpec slab;
  slab.resolution = options_.resolution;
  slab.z_min = floor_z + options_.floor_clearance;
  slab.z_max = floor_z + std::max(height, options_.floor_clearance + 0.01);
  // A free cell centre keeps the footprint `planning_margin` off the geometry, whatever the cell error (half a diagonal).
  const double margin = options_.planning_margin + options_.resolution * std::sqrt(0.5);
  const double snap = options_.planning_margin + options_.resolution;
  const MapId id = add_map(world_->ground_map(slab, footprint.radius + margin, snap));
  // A footprint within a cell of its circle gets nowhere the circle does not.
  if (!footprint.round() && footprint.radius - footprint.inscribed >= options_.resolution)
    maps_[id].polygon = MapEntry::Polygon{slab, margin, snap, footprint.polygon};
  map_ids_[key] = id;
  const MapEntry& made = maps_[id];
  spdlog::debug("ground map for r = {} m{}, h = {} m: {} x {} cells, {} occupied{}", footprint.radius,
                footprint.round() ? "" : fmt::format(" (and its {}-gon where the circle cannot pass)", footprint.polygon.size()),
                height, made.map->blocked.width(), made.map->blocked.height(), made.map->obstacles->occupied_count(),
                made.roads ? fmt::format(", a road map of {} vertices", made.roads->vertex_count()) : "");
  return id;
}

GroundPlanner::MapId GroundPlanner::add_map(std::shared_ptr<const GroundMap> map) {
  MapEntry entry;
  entry.map = std::move(map);
  entry.obstacles = entry.map->obstacles->size() > 0 && entry.map->obstacles->occupied_count() > 0;
  if (entry.obstacles && entry.map->blocked.size() > options_.field_cells)
    entry.roads = world_->road_map(entry.map, [&] { return std::make_shared<const RoadMap>(entry.map); });
  maps_.push_back(std::move(entry));
  return maps_.size() - 1;
}

std::optional<GroundPlanner::MapId> GroundPlanner::narrow(MapId map) {
  MapEntry& entry = maps_.at(map);
  if (!entry.polygon) return std::nullopt;
  if (!entry.narrow) {
    const MapEntry::Polygon polygon = *entry.polygon; // add_map may move the entries
    const MapId narrow = add_map(world_->ground_map(polygon.slab, polygon.margin, polygon.snap, polygon.corners));
    maps_.at(map).narrow = narrow;
  }
  return maps_.at(map).narrow;
}

const GroundMap& GroundPlanner::footprint_map(MapId map) {
  const auto polygon = narrow(map);
  return polygon ? *maps_.at(*polygon).map : *maps_.at(map).map;
}

bool GroundPlanner::has_obstacles(MapId map) const { return maps_.at(map).obstacles; }
bool GroundPlanner::has_roads(MapId map) const { return maps_.at(map).roads != nullptr; }
const GroundMap& GroundPlanner::map(MapId map) const { return *maps_.at(map).map; }
GridPlanner& GroundPlanner::planner(MapId map) {
  MapEntry& entry = maps_.at(map);
  if (!entry.planner) entry.planner = std::make_unique<GridPlanner>(entry.map); // its search state: 16 bytes a cell
  return *entry.planner;
}

GridPath GroundPlanner::plan(MapId map, const Vec2& from, const Vec2& to) {
  GridPath path = plan_on(map, from, to);
  if (path.found) return path;
  const auto polygon = narrow(map);
  return polygon ? plan_on(*polygon, from, to) : path;
}

GridPath GroundPlanner::plan_on(MapId map, const Vec2& from, const Vec2& to) {
  if (!has_obstacles(map)) {
    GridPath path;
    path.found = true;
    path.points = {from, to};
    path.length = (to - from).norm();
    return path;
  }
  return planner(map).plan(from, to);
}

GridPlanner& GroundPlanner::open_planner(MapId map, const Vec2& centre, double half) {
  MapEntry& entry = maps_.at(map);
  const double resolution = options_.resolution;
  const Vec2 origin = ((centre - Vec2::Constant(half)) / resolution).array().floor().matrix() * resolution;
  const int cells = static_cast<int>(std::ceil(2.0 * half / resolution));
  if (entry.window) {
    const OccupancyGrid& grid = entry.window->map().blocked;
    if (grid.origin() == origin && grid.width() == cells) return *entry.window;
  }
  auto free = std::make_shared<const OccupancyGrid>(origin, resolution, cells, cells);
  auto distance = std::make_shared<const std::vector<float>>(free->size(), std::numeric_limits<float>::infinity());
  const GroundMap& whole = *entry.map;
  entry.window = std::make_unique<GridPlanner>(
    whole.round() ? GroundMap::build(free, distance, whole.clearance, whole.snap_distance)
                  : GroundMap::build(free, distance, whole.footprint, whole.margin, whole.snap_distance));
  return *entry.window;
}

const GoalField& GroundPlanner::field(MapId map, const Cell& goal) {
  if (fields_.size() >= kFieldsHeld) fields_.clear();  // what is hot stays in the compiled world's cache
  auto& held = fields_[std::make_tuple(map, goal.x(), goal.y())];
  if (!held) {
    const auto& ground = maps_.at(map).map;
    held = world_->goal_field(ground, goal.x(), goal.y(), [&] {
      ++stats_.fields_built;
      return std::make_shared<const GoalField>(ground, goal);
    });
  }
  return *held;
}

std::shared_ptr<const RoadField> GroundPlanner::road_field(MapId map, const Cell& goal) {
  if (road_fields_.size() >= kFieldsHeld) road_fields_.clear();
  auto& held = road_fields_[std::make_tuple(map, goal.x(), goal.y())];
  if (!held) {
    const MapEntry& entry = maps_.at(map);
    held = world_->road_field(entry.roads, goal.x(), goal.y(), [&] {
      ++stats_.fields_built;
      return std::make_shared<const RoadField>(entry.roads, entry.map->blocked.centre(goal));
    });
  }
  return held;
}

const RoadAccess& GroundPlanner::access(MapId map, const Cell& start) {
  MapEntry& entry = maps_.at(map);
  if (entry.accesses.size() >= kAccessesKept) entry.accesses.clear();
  auto& held = entry.accesses[{start.x(), start.y()}];
  if (!held) held = std::make_unique<RoadAccess>(*entry.roads, entry.map->blocked.centre(start), false);
  return *held;
}

GridPath GroundPlanner::route(MapId map, const Vec2& from, const Vec2& to) {
  GridPath path = route_on(map, from, to);
  if (path.found) return path;
  const auto polygon = narrow(map);
  return polygon ? route_on(*polygon, from, to) : path;
}

GridPath GroundPlanner::route_on(MapId map, const Vec2& from, const Vec2& to) {
  if (!has_obstacles(map)) return plan_on(map, from, to);
  if (has_roads(map)) return road_route(map, from, to);
  GridPath path;
  GridPlanner& grid_planner = planner(map);
  grid_planner.clear_stamps();
  const GridEndpoints ends = grid_planner.endpoints(from, to);
  if (!ends.valid) {
    path.reason = ends.reason;
    return path;
  }
  field(map, ends.goal).descend(ends.start, path.points);
  if (path.points.empty()) {
    path.reason = no_path(from, to);
    return path;
  }
  if (ends.start_moved)
    path.points.insert(path.points.begin(), from);
  else
    path.points.front() = from;
  const Vec2 goal_point = ends.goal_moved ? grid_planner.map().blocked.centre(ends.goal) : to;
  if (path.points.size() == 1)
    path.points.push_back(goal_point);
  else
    path.points.back() = goal_point;
  grid_planner.smooth(path.points);
  path.length = polyline_length(path.points);
  path.found = true;
  return path;
}

GroundPlanner::RoadEnds GroundPlanner::road_ends(MapId map, const Vec2& from, const Vec2& to) {
  GridPlanner& grid_planner = planner(map);
  grid_planner.clear_stamps();
  RoadEnds ends;
  ends.cells = grid_planner.endpoints(from, to);
  if (!ends.cells.valid) return ends;
  const OccupancyGrid& grid = grid_planner.map().blocked;
  ends.start = ends.cells.start_moved ? grid.centre(ends.cells.start) : from;
  ends.goal = ends.cells.goal_moved ? grid.centre(ends.cells.goal) : to;
  return ends;
}

PathEstimate GroundPlanner::road_estimate(MapId map, const Vec2& from, const Vec2& to) {
  PathEstimate estimate;
  const RoadEnds ends = road_ends(map, from, to);
  if (!ends.cells.valid) {
    estimate.reason = "unreachable: " + ends.cells.reason;
    return estimate;
  }
  const double lead_in = (ends.start - from).norm(); // from a blocked start to the free cell it snapped to
  const GroundMap& ground = *maps_.at(map).map;
  if (ground.segment_free(ends.start, ends.goal, ground.padded)) {
    estimate.reachable = true;
    estimate.length = lead_in + (ends.goal - ends.start).norm();
    return estimate;
  }
  const auto goal_field = road_field(map, ends.cells.goal);
  const RoadField::Estimate road = goal_field->estimate(access(map, ends.cells.start), false);
  if (!std::isfinite(road.length)) {
    estimate.reason = "unreachable: " + no_path(from, to);
    return estimate;
  }
  estimate.reachable = true;
  estimate.length = lead_in + road.length;
  return estimate;
}

GridPath GroundPlanner::road_route(MapId map, const Vec2& from, const Vec2& to) {
  GridPath path;
  const RoadEnds ends = road_ends(map, from, to);
  if (!ends.cells.valid) {
    path.reason = ends.cells.reason;
    return path;
  }
  GridPlanner& grid_planner = planner(map);
  const GroundMap& ground = grid_planner.map();
  if (ground.segment_free(ends.start, ends.goal, ground.padded)) {
    path.points = {from};
    if (ends.cells.start_moved) path.points.push_back(ends.start);
    path.points.push_back(ends.goal);
    path.length = polyline_length(path.points);
    path.found = true;
    return path;
  }
  const auto goal_field = road_field(map, ends.cells.goal);
  const RoadAccess& start = access(map, ends.cells.start);
  const RoadField::Estimate road = goal_field->estimate(start, true);
  if (!std::isfinite(road.length)) {
    path.reason = no_path(from, to);
    return path;
  }
  grid_planner.set_corridor(road_corridor(start, *goal_field, road, kCorridorMargin));
  path = grid_planner.plan(from, to);
  grid_planner.clear_corridor();
  if (!path.found) path = grid_planner.plan(from, to); // the road's clusters were too tight: anywhere
  return path;
}

PathEstimate GroundPlanner::estimate_on(MapId map, const Vec2& from, const Vec2& to) {
  if (has_obstacles(map) && has_roads(map)) return road_estimate(map, from, to);
  PathEstimate estimate;
  const GridPath path = route_on(map, from, to);
  estimate.reachable = path.found;
  estimate.length = path.length;
  if (!path.found) estimate.reason = "unreachable: " + path.reason;
  return estimate;
}

PathEstimate GroundPlanner::estimate(MapId map, const Vec2& from, const Vec2& to) {
  ++stats_.estimates;
  const EstimateKey key{map, millimetres(from.x()), millimetres(from.y()), millimetres(to.x()), millimetres(to.y())};
  for (const auto* cache : {&estimates_, &older_estimates_})
    if (auto found = cache->find(key); found != cache->end()) {
      ++stats_.estimate_hits;
      return found->second;
    }
  PathEstimate estimate = estimate_on(map, from, to);
  if (!estimate.reachable)
    if (const auto polygon = narrow(map)) estimate = estimate_on(*polygon, from, to);
  if (estimates_.size() >= kEstimatesKept) older_estimates_ = std::move(estimates_), estimates_.clear();
  estimates_[key] = estimate;
  return estimate;
}

} // namespace hemuro::physics
