#include "physics/navigation/ground_planner.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

namespace hemuro::physics {
namespace {

long millimetres(double metres) { return std::lround(metres * 1000.0); }

} // namespace

GroundPlanner::GroundPlanner(std::shared_ptr<const CompiledWorld> world, GroundPlannerOptions options)
  : world_(std::move(world)), options_(options) {}

GroundPlanner::MapId GroundPlanner::map_for(double radius, double height, double floor_z) {
  const auto key = std::make_tuple(millimetres(radius), millimetres(height), millimetres(floor_z));
  if (auto found = map_ids_.find(key); found != map_ids_.end()) return found->second;

  SlabSpec slab;
  slab.resolution = options_.resolution;
  slab.z_min = floor_z + options_.floor_clearance;
  slab.z_max = floor_z + std::max(height, options_.floor_clearance + 0.01);
  // A free cell centre keeps the footprint `planning_margin` off the geometry, whatever the cell error (half a diagonal).
  const double clearance = radius + options_.planning_margin + options_.resolution * std::sqrt(0.5);
  MapEntry entry;
  entry.map = world_->ground_map(slab, clearance, options_.planning_margin + options_.resolution);
  entry.obstacles = entry.map->obstacles->size() > 0 && entry.map->obstacles->occupied_count() > 0;
  entry.planner = std::make_unique<GridPlanner>(entry.map);
  maps_.push_back(std::move(entry));
  map_ids_[key] = maps_.size() - 1;
  spdlog::debug("ground map for r = {} m, h = {} m: {} x {} cells, {} occupied", radius, height,
                maps_.back().map->blocked.width(), maps_.back().map->blocked.height(),
                maps_.back().map->obstacles->occupied_count());
  return maps_.size() - 1;
}

bool GroundPlanner::has_obstacles(MapId map) const { return maps_.at(map).obstacles; }
const GroundMap& GroundPlanner::map(MapId map) const { return *maps_.at(map).map; }
GridPlanner& GroundPlanner::planner(MapId map) { return *maps_.at(map).planner; }

GridPath GroundPlanner::plan(MapId map, const Vec2& from, const Vec2& to) {
  if (!has_obstacles(map)) {
    GridPath path;
    path.found = true;
    path.points = {from, to};
    path.length = (to - from).norm();
    return path;
  }
  return planner(map).plan(from, to);
}

const GoalField& GroundPlanner::field(MapId map, const Cell& goal) {
  if (fields_.size() >= 64) fields_.clear();  // what is hot stays in the compiled world's cache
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

GridPath GroundPlanner::route(MapId map, const Vec2& from, const Vec2& to) {
  if (!has_obstacles(map)) return plan(map, from, to);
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
    path.reason = fmt::format("no path from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f})", from.x(), from.y(), to.x(), to.y());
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
  for (std::size_t i = 1; i < path.points.size(); ++i) path.length += (path.points[i] - path.points[i - 1]).norm();
  path.found = true;
  return path;
}

PathEstimate GroundPlanner::estimate(MapId map, const Vec2& from, const Vec2& to) {
  ++stats_.estimates;
  const auto key = std::make_tuple(map, millimetres(from.x()), millimetres(from.y()), millimetres(to.x()),
                                   millimetres(to.y()));
  if (auto found = estimates_.find(key); found != estimates_.end()) {
    ++stats_.estimate_hits;
    return found->second;
  }
  const GridPath path = route(map, from, to);
  PathEstimate estimate;
  estimate.reachable = path.found;
  estimate.length = path.length;
  if (!path.found) estimate.reason = "unreachable: " + path.reason;
  if (estimates_.size() > 100000) estimates_.clear();
  estimates_[key] = estimate;
  return estimate;
}

} // namespace hemuro::physics
