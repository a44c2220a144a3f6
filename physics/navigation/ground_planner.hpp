#pragma once
// The ground planning of one run: the compiled world's maps per robot size
// (built once and shared by every run), an A* planner per size, and the
// path-length cache behind estimate_path (goal distance fields).

#include "physics/compiled_world.hpp"
#include "physics/navigation/ground_navigation.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/world.hpp"

#include <map>
#include <memory>
#include <tuple>

namespace hemuro::physics {

struct GroundPlannerOptions {
  double resolution = 0.05;      // [m] cell size
  double floor_clearance = 0.05; // [m] geometry lower than this above the floor is no obstacle
  double planning_margin = 0.05; // [m] kept between the robot's footprint and the geometry, beyond the cell error
};

class GroundPlanner final : public GroundNavigation {
public:

  GroundPlanner(std::shared_ptr<const CompiledWorld> world, GroundPlannerOptions options);

  // The map of a robot of `radius` x `height` on a floor at `floor_z` (built on first use) [m].
  MapId map_for(double radius, double height, double floor_z) override;
  bool has_obstacles(MapId map) const; // false: nothing to avoid (straight lines)
  const GroundMap& map(MapId map) const;
  GridPlanner& planner(MapId map);

  // The smoothed A* path from -> to (a straight line when there is nothing to avoid).
  GridPath plan(MapId map, const Vec2& from, const Vec2& to);
  // The smoothed path down the goal's distance field (built on first use, then kept):
  // the path navigation follows, and whose length estimate() gives.
  GridPath route(MapId map, const Vec2& from, const Vec2& to) override;
  // The length of route(), cached.
  PathEstimate estimate(MapId map, const Vec2& from, const Vec2& to) override;

  struct Stats {
    std::size_t fields_built = 0;
    std::size_t estimates = 0, estimate_hits = 0;
  };
  const Stats& stats() const { return stats_; }

private:
  struct MapEntry {
    std::shared_ptr<const GroundMap> map;
    std::unique_ptr<GridPlanner> planner;
    bool obstacles = false;
  };
  // The goal's field, shared with every run of the process through the compiled world.
  const GoalField& field(MapId map, const Cell& goal);

  std::shared_ptr<const CompiledWorld> world_;
  GroundPlannerOptions options_;
  std::map<std::tuple<long, long, long>, MapId> map_ids_; // (radius, height, floor) in mm
  std::vector<MapEntry> maps_;
  std::map<std::tuple<MapId, int, int>, std::shared_ptr<const GoalField>> fields_; // (map, goal cell): held while in use
  std::map<std::tuple<MapId, long, long, long, long>, PathEstimate> estimates_; // (map, from, to) in mm
  Stats stats_;
};

} // namespace hemuro::physics
