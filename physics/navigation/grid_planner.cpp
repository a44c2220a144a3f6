#include "physics/navigation/grid_planner.hpp"

#include "physics/navigation/grid_moves.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace hemuro::physics {

using detail::MoveRule;
using detail::Moves;

namespace {

constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();
constexpr double kTurnStep = 0.17; // [rad] headings tried when a polygon footprint turns on the spot

std::string point_text(const Vec2& p) { return fmt::format("({:.2f}, {:.2f})", p.x(), p.y()); }

double heading_of(const Vec2& from, const Vec2& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

// Visits the cells that the segment a-b passes through, in order, until `visit` returns false (then false).
// Through a cell corner, both cells beside it are visited too.
template <typename Visit>
bool walk_segment(const OccupancyGrid& grid, const Vec2& a, const Vec2& b, Visit&& visit) {
  const Vec2 pa = (a - grid.origin()) / grid.resolution();
  const Vec2 pb = (b - grid.origin()) / grid.resolution();
  Cell cell(static_cast<int>(std::floor(pa.x())), static_cast<int>(std::floor(pa.y())));
  const Cell end(static_cast<int>(std::floor(pb.x())), static_cast<int>(std::floor(pb.y())));
  const Vec2 delta = pb - pa;
  const int step_x = delta.x() > 0 ? 1 : (delta.x() < 0 ? -1 : 0);
  const int step_y = delta.y() > 0 ? 1 : (delta.y() < 0 ? -1 : 0);
  const double inf = std::numeric_limits<double>::infinity();
  const double t_delta_x = step_x != 0 ? 1.0 / std::abs(delta.x()) : inf;
  const double t_delta_y = step_y != 0 ? 1.0 / std::abs(delta.y()) : inf;
  double t_max_x = step_x > 0 ? (cell.x() + 1 - pa.x()) * t_delta_x : (step_x < 0 ? (pa.x() - cell.x()) * t_delta_x : inf);
  double t_max_y = step_y > 0 ? (cell.y() + 1 - pa.y()) * t_delta_y : (step_y < 0 ? (pa.y() - cell.y()) * t_delta_y : inf);
  int budget = std::abs(end.x() - cell.x()) + std::abs(end.y() - cell.y()) + 2;
  while (true) {
    if (!visit(cell)) return false;
    if (cell == end || budget-- <= 0) return true;
    if (std::abs(t_max_x - t_max_y) < 1e-9) {
      if (!visit(Cell(cell.x() + step_x, cell.y())) || !visit(Cell(cell.x(), cell.y() + step_y))) return false;
      cell += Cell(step_x, step_y);
      t_max_x += t_delta_x;
      t_max_y += t_delta_y;
      --budget;
    } else if (t_max_x < t_max_y) {
      cell.x() += step_x;
      t_max_x += t_delta_x;
    } else {
      cell.y() += step_y;
      t_max_y += t_delta_y;
    }
  }
}

// Bit k of a cell's headings: the polygon fits at the cell centre heading along move k.
std::uint8_t fitting_headings(const GroundMap& map, const Vec2& centre) {
  std::uint8_t bits = 0;
  for (int k = 0; k < 8; ++k)
    if (footprint_clear(map.footprint, *map.obstacles, *map.counts, centre,
                        std::atan2(double(detail::kMoveDy[k]), double(detail::kMoveDx[k])), map.margin))
      bits |= static_cast<std::uint8_t>(1u << k);
  return bits;
}

void pad(GroundMap& map) {
  const OccupancyGrid& blocked = map.blocked;
  map.stride = blocked.width() + 2;
  map.padded.assign(static_cast<std::size_t>(map.stride) * (blocked.height() + 2), 1);
  for (int y = 0; y < blocked.height(); ++y)
    for (int x = 0; x < blocked.width(); ++x) map.padded[map.padded_index(Cell(x, y))] = blocked.occupied(Cell(x, y)) ? 1 : 0;
}

} // namespace

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

std::shared_ptr<const GroundMap> GroundMap::build(std::shared_ptr<const OccupancyGrid> obstacles,
                                                  std::shared_ptr<const std::vector<float>> distance,
                                                  double clearance, double snap_distance) {
  auto map = std::make_shared<GroundMap>();
  map->blocked = inflate(*obstacles, *distance, clearance);
  map->obstacles = std::move(obstacles);
  map->distance = std::move(distance);
  map->clearance = clearance;
  map->snap_distance = snap_distance;
  map->footprint = Footprint::circle(clearance);
  pad(*map);
  return map;
}

std::shared_ptr<const GroundMap> GroundMap::build(std::shared_ptr<const OccupancyGrid> obstacles,
                                                  std::shared_ptr<const std::vector<float>> distance,
                                                  const Footprint& footprint, double margin, double snap_distance) {
  if (footprint.round()) return build(std::move(obstacles), std::move(distance), footprint.radius + margin, snap_distance);
  auto map = std::make_shared<GroundMap>();
  map->clearance = footprint.inscribed + margin;
  map->blocked = inflate(*obstacles, *distance, map->clearance);
  map->obstacles = std::move(obstacles);
  map->distance = std::move(distance);
  map->snap_distance = snap_distance;
  map->footprint = footprint;
  map->margin = margin;
  map->counts = std::make_shared<const RowCounts>(*map->obstacles);
  pad(*map);
  map->headings.assign(map->padded.size(), 0);
  const double everywhere = footprint.radius + margin;
  const OccupancyGrid& grid = map->blocked;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const Cell cell(x, y);
      const std::size_t i = grid.index(cell);
      if (grid.occupied(i)) continue;
      map->headings[map->padded_index(cell)] =
        (*map->distance)[i] >= everywhere ? kAllHeadings : fitting_headings(*map, grid.centre(cell));
    }
  return map;
}

bool GroundMap::free_within(const Cell& cell, double within) const {
  const int reach = static_cast<int>(std::ceil(within / blocked.resolution()));
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if (std::hypot(dx, dy) * blocked.resolution() <= within && !blocked.occupied(Cell(cell.x() + dx, cell.y() + dy)))
        return true;
  return false;
}

bool GroundMap::fits(const Vec2& centre, double heading) const {
  const Cell cell = blocked.cell_of(centre);
  if (blocked.occupied(cell)) return false;
  if (round() || headings[padded_index(cell)] == kAllHeadings) return true;
  return footprint_clear(footprint, *obstacles, *counts, centre, heading, margin);
}

bool GroundMap::turns(const Vec2& centre, double from, double to) const {
  if (round()) return !blocked.occupied(blocked.cell_of(centre));
  const Cell cell = blocked.cell_of(centre);
  if (blocked.occupied(cell)) return false;
  if (headings[padded_index(cell)] == kAllHeadings) return true;
  const double turn = std::remainder(to - from, 2.0 * std::numbers::pi);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / kTurnStep)));
  for (int s = 0; s <= steps; ++s)
    if (!footprint_clear(footprint, *obstacles, *counts, centre, from + turn * s / steps, margin)) return false;
  return true;
}

bool GroundMap::segment_free(const Vec2& a, const Vec2& b, const std::vector<std::uint8_t>& blocked_cells) const {
  const OccupancyGrid& grid = blocked;
  const bool polygon = !round();
  const double heading = polygon ? heading_of(a, b) : 0.0;
  return walk_segment(grid, a, b, [&](const Cell& cell) {
    if (cell.x() < -1 || cell.y() < -1 || cell.x() > grid.width() || cell.y() > grid.height()) return false;
    const std::size_t i = padded_index(cell);
    if (blocked_cells[i]) return false;
    return !polygon || headings[i] == kAllHeadings ||
           footprint_clear(footprint, *obstacles, *counts, grid.centre(cell), heading, margin);
  });
}

void BucketQueue::clear() {
  for (auto& bucket : ring_) bucket.clear();
  current_ = 0;
  size_ = 0;
}

void BucketQueue::push(std::uint32_t key, std::uint32_t value) {
  if (size_ == 0) current_ = key;
  ring_[key & mask_].push_back(value);
  ++size_;
}

std::pair<std::uint32_t, std::uint32_t> BucketQueue::pop() {
  while (ring_[current_ & mask_].empty()) ++current_;
  auto& bucket = ring_[current_ & mask_];
  const std::uint32_t value = bucket.back();
  bucket.pop_back();
  --size_;
  return {current_, value};
}

GridPlanner::GridPlanner(std::shared_ptr<const GroundMap> map)
  : map_(std::move(map)), blocked_(map_->padded), g_(blocked_.size(), kUnreached), parent_(blocked_.size(), -1),
    seen_(blocked_.size(), 0), closed_(blocked_.size(), 0) {}

bool GridPlanner::blocked(const Cell& cell) const {
  const OccupancyGrid& grid = map_->blocked;
  if (cell.x() < -1 || cell.y() < -1 || cell.x() > grid.width() || cell.y() > grid.height()) return true;
  return blocked_[map_->padded_index(cell)] != 0;
}

void GridPlanner::stamp_disc(const Vec2& centre, double radius) {
  const OccupancyGrid& grid = map_->blocked;
  if (grid.size() == 0 || radius <= 0.0) return;
  // Row by row, the cells whose centres lie within the disc.
  const double resolution = grid.resolution();
  const Vec2 local = (centre - grid.origin()) / resolution - Vec2::Constant(0.5); // in cell centres
  const double reach = radius / resolution;
  const int first_row = std::max(0, static_cast<int>(std::ceil(local.y() - reach)));
  const int last_row = std::min(grid.height() - 1, static_cast<int>(std::floor(local.y() + reach)));
  for (int y = first_row; y <= last_row; ++y) {
    const double dy = y - local.y();
    const double dx = std::sqrt(std::max(0.0, reach * reach - dy * dy));
    const int first = std::max(0, static_cast<int>(std::ceil(local.x() - dx)));
    const int last = std::min(grid.width() - 1, static_cast<int>(std::floor(local.x() + dx)));
    if (first > last) continue;
    const std::size_t start = map_->padded_index(Cell(first, y));
    std::fill(blocked_.begin() + static_cast<std::ptrdiff_t>(start),
              blocked_.begin() + static_cast<std::ptrdiff_t>(start + (last - first + 1)), std::uint8_t{1});
    stamped_.push_back({start, static_cast<std::size_t>(last - first + 1)});
  }
}

void GridPlanner::clear_stamps() {
  for (const auto& [start, length] : stamped_)
    std::copy_n(map_->padded.begin() + static_cast<std::ptrdiff_t>(start), length,
                blocked_.begin() + static_cast<std::ptrdiff_t>(start));
  stamped_.clear();
}

bool GridPlanner::line_of_sight(const Vec2& a, const Vec2& b) const { return map_->segment_free(a, b, blocked_); }

void GridPlanner::set_corridor(const std::vector<CellBox>& boxes) {
  if (corridor_.empty()) corridor_.assign(blocked_.size(), 0);
  if (++corridor_generation_ == 0) {
    std::fill(corridor_.begin(), corridor_.end(), 0);
    corridor_generation_ = 1;
  }
  const OccupancyGrid& grid = map_->blocked;
  for (const CellBox& box : boxes)
    for (int y = std::max(box.low.y(), 0); y <= std::min(box.high.y(), grid.height() - 1); ++y)
      for (int x = std::max(box.low.x(), 0); x <= std::min(box.high.x(), grid.width() - 1); ++x)
        corridor_[map_->padded_index(Cell(x, y))] = corridor_generation_;
  corridor_on_ = true;
}

bool GridPlanner::nearest_free(const Cell& cell, double within, Cell& out) const {
  const OccupancyGrid& grid = map_->blocked;
  const int reach = static_cast<int>(std::ceil(within / grid.resolution()));
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Cell candidate(cell.x() + dx, cell.y() + dy);
      const double distance = std::hypot(dx, dy) * grid.resolution();
      if (distance > within || distance >= best || blocked(candidate)) continue;
      best = distance;
      out = candidate;
    }
  }
  return std::isfinite(best);
}

GridEndpoints GridPlanner::endpoints(const Vec2& from, const Vec2& to) const {
  GridEndpoints ends;
  const OccupancyGrid& grid = map_->blocked;
  ends.start = grid.cell_of(from);
  ends.goal = grid.cell_of(to);
  if (!grid.contains(ends.start)) {
    ends.reason = "start " + point_text(from) + " is outside the map";
    return ends;
  }
  if (!grid.contains(ends.goal)) {
    ends.reason = "goal " + point_text(to) + " is outside the map";
    return ends;
  }
  if (map_->obstacles->occupied(ends.goal)) {
    ends.reason = "goal " + point_text(to) + " is inside an obstacle";
    return ends;
  }
  if (blocked(ends.goal)) {
    Cell free;
    if (!nearest_free(ends.goal, map_->snap_distance, free)) {
      const bool by_stamp = !grid.occupied(ends.goal);
      ends.reason = "goal " + point_text(to) +
                    (by_stamp ? " is taken by another robot"
                              : fmt::format(" is closer than {:.2f} m to an obstacle", map_->clearance));
      return ends;
    }
    ends.goal = free;
    ends.goal_moved = true;
  }
  if (blocked(ends.start)) {
    Cell free;
    if (!nearest_free(ends.start, map_->clearance + map_->snap_distance, free)) {
      ends.reason = "start " + point_text(from) + " is boxed in by obstacles";
      return ends;
    }
    ends.start = free;
    ends.start_moved = true;
  }
  ends.valid = true;
  return ends;
}

void GridPlanner::smooth(std::vector<Vec2>& points) const { smooth_path(*map_, blocked_, points); }

void smooth_path(const GroundMap& map, const std::vector<std::uint8_t>& blocked, std::vector<Vec2>& points) {
  if (points.size() <= 2) return;
  // Greedy shortcuts from the start (and for a round footprint from the goal too; the shorter result
  // wins). From each anchor the farthest visible point is found by doubling the step, then bisecting.
  // A polygon footprint drives forward only, and must be able to turn at each anchor.
  const bool polygon = !map.round();
  const auto shortcut = [&](const std::vector<Vec2>& dense, std::vector<Vec2>& out) {
    out.clear();
    out.push_back(dense.front());
    const std::size_t n = dense.size();
    std::size_t anchor = 0;
    double heading_in = 0.0;
    const auto visible = [&](std::size_t to) {
      if (!map.segment_free(dense[anchor], dense[to], blocked)) return false;
      return !polygon || anchor == 0 || map.turns(dense[anchor], heading_in, heading_of(dense[anchor], dense[to]));
    };
    while (anchor < n - 1) {
      std::size_t seen = anchor + 1; // always kept: consecutive cells see each other
      std::size_t step = 1;
      std::size_t unseen = n;        // first index known not to be visible
      while (seen + step < n) {
        if (!visible(seen + step)) {
          unseen = seen + step;
          break;
        }
        seen += step;
        step *= 2;
      }
      if (unseen == n && seen != n - 1) {
        if (visible(n - 1))
          seen = n - 1;
        else
          unseen = n - 1;
      }
      while (unseen - seen > 1) {
        const std::size_t middle = seen + (unseen - seen) / 2;
        if (visible(middle))
          seen = middle;
        else
          unseen = middle;
      }
      out.push_back(dense[seen]);
      heading_in = heading_of(dense[anchor], dense[seen]);
      anchor = seen;
    }
  };
  std::vector<Vec2> forward, backward;
  shortcut(points, forward);
  if (polygon) {
    points = std::move(forward);
    return;
  }
  std::reverse(points.begin(), points.end());
  shortcut(points, backward);
  std::reverse(backward.begin(), backward.end());
  points = polyline_length(backward) < polyline_length(forward) - 1e-9 ? std::move(backward) : std::move(forward);
}

GridPath GridPlanner::plan(const Vec2& from, const Vec2& to) {
  GridPath path;
  expanded_ = 0;
  const GridEndpoints ends = endpoints(from, to);
  if (!ends.valid) {
    path.reason = ends.reason;
    return path;
  }
  const OccupancyGrid& grid = map_->blocked;
  const Vec2 goal_point = ends.goal_moved ? grid.centre(ends.goal) : to;

  if (++generation_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  const Moves moves(map_->stride);
  const MoveRule rule(moves, blocked_.data(), *map_);
  const std::uint32_t* corridor = corridor_on_ ? corridor_.data() : nullptr;
  const std::size_t start = map_->padded_index(ends.start);
  const std::size_t goal = map_->padded_index(ends.goal);
  const int goal_x = ends.goal.x(), goal_y = ends.goal.y();
  const int stride = map_->stride;
  const auto heuristic = [&](std::size_t i) { // octile, in step-cost units: consistent
    const std::uint32_t dx = static_cast<std::uint32_t>(std::abs(static_cast<int>(i % stride) - 1 - goal_x));
    const std::uint32_t dy = static_cast<std::uint32_t>(std::abs(static_cast<int>(i / stride) - 1 - goal_y));
    return kStraightCost * std::max(dx, dy) + (kDiagonalCost - kStraightCost) * std::min(dx, dy);
  };
  open_.clear();
  g_[start] = 0;
  parent_[start] = -1;
  seen_[start] = generation_;
  open_.push(heuristic(start), static_cast<std::uint32_t>(start));
  bool found = false;
  while (!open_.empty()) {
    const std::size_t index = open_.pop().second;
    if (closed_[index] == generation_) continue;
    closed_[index] = generation_;
    ++expanded_;
    if (index == goal) {
      found = true;
      break;
    }
    const std::uint32_t g_here = g_[index];
    for (int k = 0; k < 8; ++k) {
      if (!rule.forward(index, k)) continue;
      const std::size_t i = index + moves.offset[k];
      if (closed_[i] == generation_ || (corridor && corridor[i] != corridor_generation_)) continue;
      const std::uint32_t g = g_here + rule.cost_into(i, k);
      if (seen_[i] == generation_ && g >= g_[i]) continue;
      seen_[i] = generation_;
      g_[i] = g;
      parent_[i] = static_cast<std::int32_t>(index);
      open_.push(g + heuristic(i), static_cast<std::uint32_t>(i));
    }
  }
  if (!found) {
    path.reason = "no path from " + point_text(from) + " to " + point_text(to);
    return path;
  }
  for (std::int32_t i = static_cast<std::int32_t>(goal); i >= 0; i = parent_[i])
    path.points.push_back(grid.centre(map_->padded_cell(static_cast<std::size_t>(i))));
  std::reverse(path.points.begin(), path.points.end());
  if (ends.start_moved)
    path.points.insert(path.points.begin(), from);
  else
    path.points.front() = from;
  if (path.points.size() == 1)
    path.points.push_back(goal_point);
  else
    path.points.back() = goal_point;
  smooth(path.points);
  path.length = polyline_length(path.points);
  path.found = true;
  return path;
}

GoalField::GoalField(std::shared_ptr<const GroundMap> map, const Cell& goal)
  : map_(std::move(map)), goal_(goal), cost_(map_->padded.size(), kUnreached) {
  if (!map_->blocked.contains(goal_) || map_->blocked.occupied(goal_)) return;
  const Moves moves(map_->stride);
  const MoveRule rule(moves, map_->padded.data(), *map_);
  std::vector<std::uint8_t> done(cost_.size(), 0);
  BucketQueue open{kLongestStep};
  const std::size_t start = map_->padded_index(goal_);
  cost_[start] = 0;
  open.push(0, static_cast<std::uint32_t>(start));
  while (!open.empty()) {
    const auto [cost_here, index] = open.pop();
    if (done[index]) continue;
    done[index] = 1;
    ++settled_;
    const std::uint32_t step_factor = rule.factor_into(index);
    for (int k = 0; k < 8; ++k) {
      if (!rule.backward(index, k)) continue;
      const std::size_t i = index + moves.offset[k];
      const std::uint32_t cost = cost_here + moves.cost[k] * step_factor;
      if (done[i] || cost >= cost_[i]) continue;
      cost_[i] = cost;
      open.push(cost, static_cast<std::uint32_t>(i));
    }
  }
}

double GoalField::cost(const Cell& cell) const {
  const OccupancyGrid& grid = map_->blocked;
  if (!grid.contains(cell) || grid.occupied(cell)) return std::numeric_limits<double>::infinity();
  const std::uint32_t c = cost_[map_->padded_index(cell)];
  return c != kUnreached ? static_cast<double>(c) / kStraightCost * grid.resolution()
                         : std::numeric_limits<double>::infinity();
}

void GoalField::descend(const Cell& from, std::vector<Vec2>& out) const {
  out.clear();
  if (!std::isfinite(cost(from))) return;
  const OccupancyGrid& grid = map_->blocked;
  const Moves moves(map_->stride);
  const MoveRule rule(moves, map_->padded.data(), *map_);
  const std::size_t goal = map_->padded_index(goal_);
  std::size_t at = map_->padded_index(from);
  out.push_back(grid.centre(from));
  for (std::size_t guard = 0; at != goal && guard < cost_.size(); ++guard) {
    const std::uint32_t here = cost_[at];
    std::uint32_t best = kUnreached;
    std::size_t best_index = at;
    for (int k = 0; k < 8; ++k) {
      if (!rule.forward(at, k)) continue;
      const std::size_t i = at + moves.offset[k];
      if (cost_[i] >= here) continue;
      const std::uint32_t through = cost_[i] + rule.cost_into(i, k);
      if (through < best) {
        best = through;
        best_index = i;
      }
    }
    if (best_index == at) {
      out.clear();
      return;
    }
    at = best_index;
    out.push_back(grid.centre(map_->padded_cell(at)));
  }
}

} // namespace hemuro::physics
