#pragma once
// The ground planning of one run: the compiled world's maps per robot size and
// shape (built once and shared by every run), an A* planner per map, and the
// path lengths behind estimate_path. A map of up to field_cells cells routes down
// goal distance fields (Dijkstra over the whole map, exact); a larger one through
// its road map (road_map.hpp): estimates from the road, routes by A* inside the
// clusters the road passes. A robot whose footprint is a polygon plans with its
// circumscribed circle (room to turn anywhere) and, where that finds no way,
// with the polygon at the heading it drives (through a door the circle cannot pass).

#include "physics/compiled_world.hpp"
#include "physics/navigation/ground_navigation.hpp"
#include "physics/navigation/grid_planner.hpp"
#include "physics/navigation/road_map.hpp"
#include "physics/world.hpp"

#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

namespace hemuro::physics {

struct GroundPlannerOptions {
  double resolution = 0.05;      // [m] cell size
  double floor_clearance = 0.05; // [m] geometry lower than this above the floor is no obstacle
  double planning_margin = 0.05; // [m] kept between the robot's footprint and the geometry, beyond the cell error
  std::size_t field_cells = 1'000'000; // maps with more cells plan through a road map
};

class GroundPlanner final : public GroundNavigation {
public:
  GroundPlanner(std::shared_ptr<const CompiledWorld> world, GroundPlannerOptions options);

  using GroundNavigation::map_for;
  // The map of a robot of `footprint` x `height` on a floor at `floor_z` (built on first use) [m]: its
  // circumscribed circle's, with the polygon's behind it.
  MapId map_for(const Footprint& footprint, double height, double floor_z) override;
  // The map of the footprint itself: the polygon's (built on first use), or for a circle the map.
  const GroundMap& footprint_map(MapId map);
  bool has_obstacles(MapId map) const; // false: nothing to avoid (straight lines)
  bool has_roads(MapId map) const;     // true: estimates and routes go through its road map
  const GroundMap& map(MapId map) const;
  GridPlanner& planner(MapId map);

  // The smoothed A* path from -> to (a straight line when there is nothing to avoid).
  GridPath plan(MapId map, const Vec2& from, const Vec2& to);
  // For a map with nothing to avoid: a planner on an all-free window of its cells, `half` [m] each way
  // around `centre`, for the few searches that need cells there (replans around robots, steps aside).
  GridPlanner& open_planner(MapId map, const Vec2& centre, double half);
  // The path navigation follows: down the goal's distance field, or by A* inside the road's clusters.
  GridPath route(MapId map, const Vec2& from, const Vec2& to) override;
  // The length of route() (on a road map, the road's), cached.
  PathEstimate estimate(MapId map, const Vec2& from, const Vec2& to) override;

  struct Stats {
    std::size_t fields_built = 0; // goal and road fields this run built
    std::size_t estimates = 0, estimate_hits = 0;
  };
  const Stats& stats() const { return stats_; }

private:
  struct MapEntry {
    std::shared_ptr<const GroundMap> map;
    std::unique_ptr<GridPlanner> planner; // on first use
    bool obstacles = false;
    std::shared_ptr<const RoadMap> roads;
    std::unique_ptr<GridPlanner> window; // open_planner's, rebuilt when it is asked for another window
    // A polygon's own map, for where the circle's finds no way: what builds it, and once built, its id.
    struct Polygon {
      SlabSpec slab;
      double margin = 0.0, snap = 0.0;
      std::vector<Vec2> corners;
    };
    std::optional<Polygon> polygon;
    std::optional<MapId> narrow;
    std::map<std::pair<int, int>, std::unique_ptr<RoadAccess>> accesses; // by start cell, a few at a time
  };
  MapId add_map(std::shared_ptr<const GroundMap> map);
  std::optional<MapId> narrow(MapId map);
  GridPath plan_on(MapId map, const Vec2& from, const Vec2& to);
  GridPath route_on(MapId map, const Vec2& from, const Vec2& to);
  PathEstimate estimate_on(MapId map, const Vec2& from, const Vec2& to);
  // The goal's field, shared with every run of the process through the compiled world.
  const GoalField& field(MapId map, const Cell& goal);
  std::shared_ptr<const RoadField> road_field(MapId map, const Cell& goal);
  const RoadAccess& access(MapId map, const Cell& start);
  // Where a road estimate or route starts and ends (snapped like GridPlanner::endpoints), or why it cannot.
  struct RoadEnds {
    GridEndpoints cells;
    Vec2 start, goal; // what the road joins: the free cells' centres
  };
  RoadEnds road_ends(MapId map, const Vec2& from, const Vec2& to);
  PathEstimate road_estimate(MapId map, const Vec2& from, const Vec2& to);
  GridPath road_route(MapId map, const Vec2& from, const Vec2& to);

  std::shared_ptr<const CompiledWorld> world_;
  GroundPlannerOptions options_;
  std::map<std::vector<long>, MapId> map_ids_; // (radius, height, floor, polygon...) in mm
  std::vector<MapEntry> maps_;
  std::map<std::tuple<MapId, int, int>, std::shared_ptr<const GoalField>> fields_; // (map, goal cell): held while in use
  std::map<std::tuple<MapId, int, int>, std::shared_ptr<const RoadField>> road_fields_;
  // (map, from, to) in mm; two generations: the older one is dropped when the newer one fills up.
  using EstimateKey = std::tuple<MapId, long, long, long, long>;
  std::map<EstimateKey, PathEstimate> estimates_, older_estimates_;
  Stats stats_;
};

} // namespace hemuro::physics
