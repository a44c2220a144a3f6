#pragma once
// The ground planner on an occupancy grid: A* (8-connected, octile heuristic,
// no corner cutting) with line-of-sight smoothing, and goal distance fields
// (Dijkstra from a goal over the whole map) that give the path to that goal from
// anywhere. Step costs are integers (29 straight, 41 diagonal) so that both
// searches run on bucket queues; smoothing makes the paths any-angle anyway.
// A robot whose footprint is a polygon plans on the map of its inscribed circle,
// moving only at headings at which the polygon fits (grid_moves.hpp).

#include "physics/navigation/footprint.hpp"
#include "physics/navigation/occupancy_grid.hpp"

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hemuro::physics {

// Step costs of the searches, in units of 1/29 cell: 41/29 = 1.4138 for a diagonal.
constexpr std::uint32_t kStraightCost = 29;
constexpr std::uint32_t kDiagonalCost = 41;
// A polygon footprint: GroundMap::headings of a cell where it fits at every heading, and the factor on the
// step cost into a cell where it fits only at some (paths keep the room to turn unless they need it).
constexpr std::uint8_t kAllHeadings = 0xFF;
constexpr std::uint32_t kBandPenalty = 3;
constexpr std::uint32_t kLongestStep = kDiagonalCost * kBandPenalty;

// What a robot of one size and shape may not enter. Immutable once built; shared by
// every robot of that size and shape.
struct GroundMap {
  std::shared_ptr<const OccupancyGrid> obstacles;      // the static geometry in the robot's slab
  std::shared_ptr<const std::vector<float>> distance;  // [m] from each cell centre to the nearest obstacle cell
  OccupancyGrid blocked;                               // obstacles inflated by `clearance`
  double clearance = 0.0;                              // [m] least distance of a free cell centre to an obstacle cell
  double snap_distance = 0.0;                          // [m] how far a blocked start or goal may move to a free cell
  // A polygon footprint (empty for a circle): `clearance` is its inscribed radius plus `margin`; a cell
  // farther than its radius plus `margin` from every obstacle cell fits it at every heading.
  Footprint footprint;
  double margin = 0.0;                          // [m] kept between the polygon and obstacle cell centres
  std::vector<std::uint8_t> headings;           // padded: bit k set where the polygon fits heading along move k
  std::shared_ptr<const RowCounts> counts;      // of `obstacles`, for footprint_clear
  // `blocked` with a border of blocked cells all around, so that searches need no bounds checks.
  std::vector<std::uint8_t> padded;
  int stride = 0; // = blocked.width() + 2
  std::size_t padded_index(const Cell& cell) const {
    return static_cast<std::size_t>(cell.y() + 1) * stride + static_cast<std::size_t>(cell.x() + 1);
  }
  Cell padded_cell(std::size_t index) const {
    return Cell(static_cast<int>(index % stride) - 1, static_cast<int>(index / stride) - 1);
  }

  bool round() const { return headings.empty(); }
  // Whether the footprint fits at (centre, heading) [m, rad]; a round one wherever the cell is free.
  bool fits(const Vec2& centre, double heading) const;
  // Whether it can turn from heading `from` to `to` (the shorter way) on the spot at `centre`.
  bool turns(const Vec2& centre, double from, double to) const;
  // Whether a robot may drive straight from a to b: every cell passed is free and the footprint, at the
  // segment's heading, fits wherever it does not fit at every heading. `blocked` is `padded` or a copy of it.
  bool segment_free(const Vec2& a, const Vec2& b, const std::vector<std::uint8_t>& blocked) const;
  // The largest snap: how far from a blocked start a free cell may be.
  double start_reach() const { return clearance + snap_distance; }
  // Whether some free cell lies within `within` [m] of `cell` (centre to centre).
  bool free_within(const Cell& cell, double within) const;

  // A round footprint's map: free cell centres keep `clearance` off every obstacle cell centre.
  static std::shared_ptr<const GroundMap> build(std::shared_ptr<const OccupancyGrid> obstacles,
                                                std::shared_ptr<const std::vector<float>> distance,
                                                double clearance, double snap_distance);
  // A polygon's map: it keeps `margin` off every obstacle cell centre.
  static std::shared_ptr<const GroundMap> build(std::shared_ptr<const OccupancyGrid> obstacles,
                                                std::shared_ptr<const std::vector<float>> distance,
                                                const Footprint& footprint, double margin, double snap_distance);
};

// A monotone priority queue for small integer step costs (Dial's buckets): a
// key pushed is never below the last key popped nor more than `span` above it.
// Among equal keys, the last pushed comes first.
class BucketQueue {
public:
  explicit BucketQueue(std::uint32_t span) : ring_(std::bit_ceil(span + 1)), mask_(static_cast<std::uint32_t>(ring_.size() - 1)) {}
  void clear();
  bool empty() const { return size_ == 0; }
  void push(std::uint32_t key, std::uint32_t value);
  std::pair<std::uint32_t, std::uint32_t> pop(); // (key, value)

private:
  std::vector<std::vector<std::uint32_t>> ring_; // a power of two long
  std::uint32_t mask_;
  std::uint32_t current_ = 0;
  std::size_t size_ = 0;
};

struct GridPath {
  bool found = false;
  std::vector<Vec2> points; // world frame [m], `from` first, the goal (or the free cell next to it) last
  double length = 0.0;      // [m] along points
  std::string reason;       // not found only
};

// Where a query starts and ends on the grid, or why it cannot.
struct GridEndpoints {
  bool valid = false;
  Cell start, goal;
  bool start_moved = false, goal_moved = false; // snapped to the nearest free cell
  std::string reason;
};

// Cells (x0, y0) to (x1, y1), inclusive.
struct CellBox {
  Cell low, high;
};

class GridPlanner {
public:
  explicit GridPlanner(std::shared_ptr<const GroundMap> map);

  const GroundMap& map() const { return *map_; }

  // A* from `from` to `to`, smoothed; inside the corridor when one is set.
  GridPath plan(const Vec2& from, const Vec2& to);

  // Temporarily blocked discs (other robots); they apply to plan() and line_of_sight().
  void stamp_disc(const Vec2& centre, double radius);
  void clear_stamps();
  // plan() searches only these cells until clear_corridor().
  void set_corridor(const std::vector<CellBox>& boxes);
  void clear_corridor() { corridor_on_ = false; }

  bool blocked(const Cell& cell) const;
  // True when a robot may drive straight from a to b (GroundMap::segment_free, stamps included).
  bool line_of_sight(const Vec2& a, const Vec2& b) const;

  GridEndpoints endpoints(const Vec2& from, const Vec2& to) const;

  // Line-of-sight shortcuts over a dense path (cell centres), greedy from either end,
  // the shorter kept; the first and last points stay. A polygon footprint must also be
  // able to turn at each point kept.
  void smooth(std::vector<Vec2>& points) const;

  std::size_t expanded_last() const { return expanded_; } // cells expanded by the last plan()

private:
  bool nearest_free(const Cell& cell, double within, Cell& out) const;

  std::shared_ptr<const GroundMap> map_;
  std::vector<std::uint8_t> blocked_;  // map_->padded with the stamps; indexed like it
  std::vector<std::uint32_t> g_;       // [1/29 cell] cost from the start
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> seen_;    // == generation_: g_ valid
  std::vector<std::uint32_t> closed_;  // == generation_: expanded
  std::uint32_t generation_ = 0;
  std::vector<std::uint32_t> corridor_; // == corridor_generation_: inside the corridor
  std::uint32_t corridor_generation_ = 0;
  bool corridor_on_ = false;
  std::vector<std::pair<std::size_t, std::size_t>> stamped_; // stretches of a row (padded index, length) under stamps
  BucketQueue open_{2 * kLongestStep};
  std::size_t expanded_ = 0;
};

// The length of a polyline [m].
double polyline_length(const std::vector<Vec2>& points);
// GridPlanner::smooth over `blocked` (`map.padded`, or a copy of it with stamps).
void smooth_path(const GroundMap& map, const std::vector<std::uint8_t>& blocked, std::vector<Vec2>& points);

// A goal's distance field over a map: Dijkstra from the goal over every
// reachable cell, settled once at construction, then read-only (so that every
// run and thread of a process shares it through the compiled world).
class GoalField {
public:
  GoalField(std::shared_ptr<const GroundMap> map, const Cell& goal);

  const Cell& goal() const { return goal_; }
  // Path cost [m] (octile metric) from `cell` to the goal; +inf when unreachable.
  double cost(const Cell& cell) const;
  // The optimal grid path from `cell` to the goal as cell centres (empty when unreachable).
  void descend(const Cell& cell, std::vector<Vec2>& out) const;
  std::size_t settled() const { return settled_; }
  std::size_t bytes() const { return cost_.size() * sizeof(std::uint32_t); }

private:
  std::shared_ptr<const GroundMap> map_;
  Cell goal_;
  std::vector<std::uint32_t> cost_; // [1/29 cell] by padded index; kUnreached when unreachable
  std::size_t settled_ = 0;
};

} // namespace hemuro::physics
