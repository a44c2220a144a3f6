#include "physics/navigation/road_map.hpp"

#include "physics/navigation/grid_moves.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <map>
#include <queue>

namespace hemuro::physics {

using detail::MoveRule;
using detail::Moves;

namespace {

constexpr std::uint32_t kUnreached = std::numeric_limits<std::uint32_t>::max();
constexpr float kNoWay = std::numeric_limits<float>::infinity();
constexpr double kBucketCells = 0.2; // a road field's buckets are this much of a cell wide (edges are a cell or longer)
constexpr std::uint32_t kShortcutHops = 6; // vertices past the first that an estimate tries to drive to straight

// A Dijkstra over the cells of one box of a map, from `start` (towards: to it), with the way back.
struct BoxSearch {
  CellBox box;
  int width = 0, height = 0;
  std::vector<std::uint32_t> cost;  // [1/29 cell]
  std::vector<std::int32_t> parent; // the neighbour on the way back to `start`; -1 at the start and where unreached

  bool inside(const Cell& c) const {
    return c.x() >= box.low.x() && c.y() >= box.low.y() && c.x() <= box.high.x() && c.y() <= box.high.y();
  }
  std::size_t local(const Cell& c) const {
    return static_cast<std::size_t>(c.y() - box.low.y()) * width + static_cast<std::size_t>(c.x() - box.low.x());
  }
  Cell cell(std::size_t i) const {
    return Cell(box.low.x() + static_cast<int>(i % width), box.low.y() + static_cast<int>(i / width));
  }
};

void search_box(const GroundMap& map, const CellBox& box, const Cell& start, bool towards, BoxSearch& out) {
  out.box = box;
  out.width = box.high.x() - box.low.x() + 1;
  out.height = box.high.y() - box.low.y() + 1;
  const std::size_t cells = static_cast<std::size_t>(out.width) * out.height;
  out.cost.assign(cells, kUnreached);
  out.parent.assign(cells, -1);
  if (!out.inside(start)) return;
  const Moves moves(map.stride);
  const MoveRule rule(moves, map.padded.data(), map);
  thread_local BucketQueue open{kLongestStep}; // kept: its buckets' storage is what costs
  thread_local std::vector<std::uint8_t> done;
  open.clear();
  done.assign(cells, 0);
  const std::size_t first = out.local(start);
  out.cost[first] = 0;
  open.push(0, static_cast<std::uint32_t>(first));
  while (!open.empty()) {
    const auto [cost_here, index] = open.pop();
    if (done[index]) continue;
    done[index] = 1;
    const Cell here = out.cell(index);
    const std::size_t padded = map.padded_index(here);
    const std::uint32_t factor_here = rule.factor_into(padded);
    for (int k = 0; k < 8; ++k) {
      const Cell next(here.x() + detail::kMoveDx[k], here.y() + detail::kMoveDy[k]);
      if (!out.inside(next)) continue;
      const std::size_t i = out.local(next);
      if (done[i]) continue;
      std::uint32_t step;
      if (towards) {
        if (!rule.backward(padded, k)) continue;
        step = moves.cost[k] * factor_here;
      } else {
        if (!rule.forward(padded, k)) continue;
        step = rule.cost_into(padded + moves.offset[k], k);
      }
      const std::uint32_t cost = cost_here + step;
      if (cost >= out.cost[i]) continue;
      out.cost[i] = cost;
      out.parent[i] = static_cast<std::int32_t>(index);
      open.push(cost, static_cast<std::uint32_t>(i));
    }
  }
}

// The smoothed length of a searched way (`parent` over the cells of `box`) between `near` (the search's start)
// and `far` (a cell it reached), as a robot drives it: from near to far, or (towards) from far to near; the ends
// are the points themselves.
double way_length(const GroundMap& map, const CellBox& box, const std::vector<std::int32_t>& parent, const Vec2& near,
                  const Vec2& far, bool towards) {
  BoxSearch frame;
  frame.box = box;
  frame.width = box.high.x() - box.low.x() + 1;
  std::vector<Vec2> points;
  const Cell far_cell = map.blocked.cell_of(far);
  for (std::int32_t i = static_cast<std::int32_t>(frame.local(far_cell)); i >= 0; i = parent[i])
    points.push_back(map.blocked.centre(frame.cell(static_cast<std::size_t>(i))));
  points.front() = far;
  if (points.size() == 1) points.push_back(near);
  else points.back() = near;
  if (!towards) std::reverse(points.begin(), points.end());
  smooth_path(map, map.padded, points);
  return polyline_length(points);
}

} // namespace

RoadMap::RoadMap(std::shared_ptr<const GroundMap> map, RoadMapOptions options)
  : map_(std::move(map)), options_(options) {
  const OccupancyGrid& grid = map_->blocked;
  const int size = std::max(options_.cluster_cells, 2);
  options_.cluster_cells = size;
  options_.spacing = std::max(options_.spacing, 1);
  clusters_x_ = (grid.width() + size - 1) / size;
  clusters_y_ = (grid.height() + size - 1) / size;
  const std::size_t clusters = static_cast<std::size_t>(clusters_x_) * clusters_y_;
  const Moves moves(map_->stride);
  const MoveRule rule(moves, map_->padded.data(), *map_);
  const double resolution = grid.resolution();

  // Crossings: along each border, the stretches where a robot can step from one side to the other.
  std::map<std::pair<int, int>, std::uint32_t> vertex_of; // (x, y) -> vertex
  std::vector<std::vector<std::uint32_t>> members(clusters);
  struct Arc {
    std::uint32_t from, to;
    float metres;
  };
  std::vector<Arc> arcs;
  const auto vertex = [&](const Cell& cell) {
    auto [it, fresh] = vertex_of.try_emplace({cell.x(), cell.y()}, static_cast<std::uint32_t>(cells_.size()));
    if (fresh) {
      cells_.push_back(cell);
      members[cluster_of(cell)].push_back(it->second);
    }
    return it->second;
  };
  // side a, then b = a + step; `forward` and `back` are the moves a -> b and b -> a.
  const auto cross = [&](const Cell& a, const Cell& step, int forward, int back) {
    const std::size_t pa = map_->padded_index(a), pb = map_->padded_index(a + step);
    const bool there = rule.forward(pa, forward), back_again = rule.forward(pb, back);
    return std::make_pair(there, back_again);
  };
  const auto place = [&](const Cell& start, const Cell& along, int length, const Cell& step, int forward, int back) {
    // One crossing per `spacing` cells, spread evenly over the stretch.
    const int count = std::max(1, static_cast<int>(std::lround(double(length) / options_.spacing)));
    for (int n = 0; n < count; ++n) {
      const int offset = static_cast<int>((2 * n + 1) * length / (2 * count));
      const Cell a = start + along * offset;
      const auto [there, back_again] = cross(a, step, forward, back);
      const std::uint32_t va = vertex(a), vb = vertex(a + step);
      if (there) arcs.push_back({va, vb, static_cast<float>(resolution)});
      if (back_again) arcs.push_back({vb, va, static_cast<float>(resolution)});
    }
  };
  const auto scan = [&](const Cell& first, const Cell& along, int cells, const Cell& step, int forward, int back) {
    int run = 0;
    for (int i = 0; i <= cells; ++i) {
      bool open = false;
      if (i < cells) {
        const auto [there, back_again] = cross(first + along * i, step, forward, back);
        open = there || back_again;
      }
      if (open) {
        ++run;
        continue;
      }
      if (run > 0) place(first + along * (i - run), along, run, step, forward, back);
      run = 0;
    }
  };
  for (int cy = 0; cy < clusters_y_; ++cy)
    for (int cx = 0; cx < clusters_x_; ++cx) {
      const CellBox box = cluster_box(cy * clusters_x_ + cx);
      if (cx + 1 < clusters_x_) // east border: moves +x (0) and -x (1)
        scan(Cell(box.high.x(), box.low.y()), Cell(0, 1), box.high.y() - box.low.y() + 1, Cell(1, 0), 0, 1);
      if (cy + 1 < clusters_y_) // north border: moves +y (2) and -y (3)
        scan(Cell(box.low.x(), box.high.y()), Cell(1, 0), box.high.x() - box.low.x() + 1, Cell(0, 1), 2, 3);
    }

  // Inside each cluster: every vertex to every other it can reach there.
  BoxSearch search;
  const bool symmetric = map_->round();
  for (std::size_t c = 0; c < clusters; ++c) {
    const auto& here = members[c];
    const CellBox box = cluster_box(static_cast<int>(c));
    for (std::size_t i = 0; i < here.size(); ++i) {
      const Vec2 a = grid.centre(cells_[here[i]]);
      bool searched = false;
      for (std::size_t j = symmetric ? i + 1 : 0; j < here.size(); ++j) {
        if (j == i) continue;
        const Vec2 b = grid.centre(cells_[here[j]]);
        double metres;
        if (map_->segment_free(a, b, map_->padded)) {
          metres = (b - a).norm();
        } else {
          if (!searched) search_box(*map_, box, cells_[here[i]], false, search);
          searched = true;
          if (search.cost[search.local(cells_[here[j]])] == kUnreached) continue;
          metres = way_length(*map_, box, search.parent, a, b, false);
        }
        arcs.push_back({here[i], here[j], static_cast<float>(metres)});
        if (symmetric) arcs.push_back({here[j], here[i], static_cast<float>(metres)});
      }
    }
  }

  cluster_first_.assign(clusters + 1, 0);
  for (std::size_t c = 0; c < clusters; ++c) cluster_first_[c + 1] = cluster_first_[c] + static_cast<std::uint32_t>(members[c].size());
  for (const auto& m : members) cluster_vertices_.insert(cluster_vertices_.end(), m.begin(), m.end());
  const auto index = [&](auto end_of, auto other_of, std::vector<std::uint32_t>& first, std::vector<Edge>& edges) {
    first.assign(cells_.size() + 1, 0);
    for (const Arc& arc : arcs) ++first[end_of(arc) + 1];
    for (std::size_t v = 0; v < cells_.size(); ++v) first[v + 1] += first[v];
    edges.resize(arcs.size());
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (const Arc& arc : arcs) edges[fill[end_of(arc)]++] = Edge{other_of(arc), arc.metres};
  };
  index([](const Arc& a) { return a.from; }, [](const Arc& a) { return a.to; }, out_first_, out_);
  index([](const Arc& a) { return a.to; }, [](const Arc& a) { return a.from; }, in_first_, in_);
  for (const Arc& arc : arcs) longest_ = std::max(longest_, arc.metres);
}

LengthBuckets::LengthBuckets(double width, double longest_edge)
  : width_(width), ring_(std::bit_ceil(static_cast<std::uint64_t>(std::ceil(longest_edge / width)) + 2)),
    mask_(ring_.size() - 1) {}

void LengthBuckets::push(float length, std::uint32_t vertex) {
  const auto bucket = static_cast<std::uint64_t>(double(length) / width_);
  if (size_ == 0 || bucket < current_) current_ = bucket;
  ring_[bucket & mask_].emplace_back(length, vertex);
  ++size_;
}

double LengthBuckets::lowest() const {
  while (ring_[current_ & mask_].empty()) ++current_;
  return double(current_) * width_;
}

std::pair<float, std::uint32_t> LengthBuckets::pop() {
  lowest();
  auto& bucket = ring_[current_ & mask_];
  const auto item = bucket.back();
  bucket.pop_back();
  --size_;
  return item;
}

int RoadMap::cluster_of(const Cell& cell) const {
  const int size = options_.cluster_cells;
  const int cx = std::clamp(cell.x() / size, 0, std::max(clusters_x_ - 1, 0));
  const int cy = std::clamp(cell.y() / size, 0, std::max(clusters_y_ - 1, 0));
  return cy * clusters_x_ + cx;
}

CellBox RoadMap::cluster_box(int cluster) const {
  const int size = options_.cluster_cells;
  const int cx = cluster % std::max(clusters_x_, 1), cy = cluster / std::max(clusters_x_, 1);
  const OccupancyGrid& grid = map_->blocked;
  return CellBox{Cell(cx * size, cy * size),
                 Cell(std::min((cx + 1) * size, grid.width()) - 1, std::min((cy + 1) * size, grid.height()) - 1)};
}

std::span<const std::uint32_t> RoadMap::vertices_of(int cluster) const {
  return {cluster_vertices_.data() + cluster_first_[cluster], cluster_first_[cluster + 1] - cluster_first_[cluster]};
}

std::span<const RoadMap::Edge> RoadMap::edges_from(std::uint32_t vertex) const {
  return {out_.data() + out_first_[vertex], out_first_[vertex + 1] - out_first_[vertex]};
}

std::span<const RoadMap::Edge> RoadMap::edges_to(std::uint32_t vertex) const {
  return {in_.data() + in_first_[vertex], in_first_[vertex + 1] - in_first_[vertex]};
}

std::size_t RoadMap::bytes() const {
  return cells_.size() * sizeof(Cell) + (cluster_first_.size() + cluster_vertices_.size()) * sizeof(std::uint32_t) +
         (out_first_.size() + in_first_.size()) * sizeof(std::uint32_t) + (out_.size() + in_.size()) * sizeof(Edge);
}

RoadAccess::RoadAccess(const RoadMap& roads, const Vec2& point, bool towards, bool complete)
  : roads_(&roads), point_(point), towards_(towards) {
  const GroundMap& map = roads.map();
  const Cell cell = map.blocked.cell_of(point);
  if (!map.blocked.contains(cell)) return;
  cluster_ = roads.cluster_of(cell);
  box_ = roads.cluster_box(cluster_);
  const auto straight = [&](std::uint32_t v) {
    const Vec2 centre = map.blocked.centre(roads.cell(v));
    return towards ? map.segment_free(centre, point, map.padded) : map.segment_free(point, centre, map.padded);
  };
  // The vertices of its cluster: straight to those it sees; the search inside the cluster unless it sees them all.
  for (std::uint32_t v : roads.vertices_of(cluster_))
    if (straight(v)) vertices_.emplace_back(v, static_cast<float>((map.blocked.centre(roads.cell(v)) - point).norm()));
  if (complete) search();
  if (vertices_.size() != roads.vertices_of(cluster_).size()) {
    vertices_.clear();
    search();
    for (std::uint32_t v : roads.vertices_of(cluster_)) {
      if (cost_[local_index(roads.cell(v))] == kUnreached) continue;
      vertices_.emplace_back(v, static_cast<float>(local_length(map.blocked.centre(roads.cell(v)))));
    }
  }
  if (!complete) return;
  // A complete one also goes straight to the vertices of the clusters around that it sees: no bend at its border.
  const Cell centre_cluster(cell.x() / roads.options().cluster_cells, cell.y() / roads.options().cluster_cells);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Cell at = (centre_cluster + Cell(dx, dy)) * roads.options().cluster_cells;
      if ((dx == 0 && dy == 0) || !map.blocked.contains(at)) continue;
      for (std::uint32_t v : roads.vertices_of(roads.cluster_of(at)))
        if (straight(v))
          vertices_.emplace_back(v, static_cast<float>((map.blocked.centre(roads.cell(v)) - point).norm()));
    }
}

void RoadAccess::search() const {
  if (!cost_.empty() || cluster_ < 0) return;
  BoxSearch found;
  search_box(roads_->map(), box_, roads_->map().blocked.cell_of(point_), towards_, found);
  cost_ = std::move(found.cost);
  parent_ = std::move(found.parent);
}

std::size_t RoadAccess::local_index(const Cell& cell) const {
  const int width = box_.high.x() - box_.low.x() + 1;
  return static_cast<std::size_t>(cell.y() - box_.low.y()) * width + static_cast<std::size_t>(cell.x() - box_.low.x());
}

double RoadAccess::local_length(const Vec2& other) const {
  const GroundMap& map = roads_->map();
  const Cell cell = map.blocked.cell_of(other);
  const bool inside = cluster_ >= 0 && cell.x() >= box_.low.x() && cell.y() >= box_.low.y() &&
                      cell.x() <= box_.high.x() && cell.y() <= box_.high.y();
  if (!inside) return std::numeric_limits<double>::infinity();
  if (towards_ ? map.segment_free(other, point_, map.padded) : map.segment_free(point_, other, map.padded))
    return (other - point_).norm();
  search();
  if (cost_[local_index(cell)] == kUnreached) return std::numeric_limits<double>::infinity();
  return way_length(map, box_, parent_, point_, other, towards_);
}

std::size_t RoadAccess::bytes() const {
  return cost_.size() * sizeof(std::uint32_t) + parent_.size() * sizeof(std::int32_t) +
         vertices_.size() * sizeof(vertices_[0]);
}

RoadField::RoadField(std::shared_ptr<const RoadMap> roads, const Vec2& goal)
  : roads_(std::move(roads)), goal_(*roads_, goal, true, true), cost_(roads_->vertex_count(), kNoWay),
    next_(roads_->vertex_count(), kGoal), settled_(roads_->vertex_count(), 0),
    open_(kBucketCells * roads_->map().blocked.resolution(),
          std::max<double>(roads_->longest_edge(), 3.0 * roads_->options().cluster_cells * roads_->map().blocked.resolution())) {
  // The goal's vertices may lie across its cluster and the ones around: no farther than three clusters' sides.
  for (const auto& [vertex, metres] : goal_.vertices()) {
    if (!(metres < cost_[vertex])) continue;
    cost_[vertex] = metres;
    open_.push(metres, vertex);
  }
}

void RoadField::settle(const std::vector<std::pair<std::uint32_t, float>>& wanted, double& bound) const {
  std::size_t left = 0;
  for (const auto& [vertex, metres] : wanted) {
    if (settled_[vertex])
      bound = std::min(bound, double(metres) + double(cost_[vertex]));
    else
      ++left;
  }
  while (left > 0 && !open_.empty() && open_.lowest() < bound) {
    const auto [cost, vertex] = open_.pop();
    if (settled_[vertex] || cost > cost_[vertex]) continue;
    settled_[vertex] = 1;
    for (const auto& [v, metres] : wanted)
      if (v == vertex) {
        --left;
        bound = std::min(bound, double(metres) + double(cost));
      }
    for (const RoadMap::Edge& edge : roads_->edges_to(vertex)) {
      const float through = cost + edge.metres;
      if (settled_[edge.vertex] || through >= cost_[edge.vertex]) continue;
      cost_[edge.vertex] = through;
      next_[edge.vertex] = vertex;
      open_.push(through, edge.vertex);
    }
  }
}

RoadField::Estimate RoadField::estimate(const RoadAccess& from, bool with_vertices) const {
  Estimate best;
  const GroundMap& map = roads_->map();
  if (map.segment_free(from.point(), goal_.point(), map.padded)) {
    best.length = (goal_.point() - from.point()).norm();
    return best;
  }
  if (from.cluster() == goal_.cluster()) best.length = from.local_length(goal_.point());
  const double inside = best.length;
  std::lock_guard lock(mutex_);
  settle(from.vertices(), best.length);
  if (!(best.length < inside)) return best; // inside the cluster, or no way
  std::uint32_t first = kGoal;
  for (const auto& [vertex, metres] : from.vertices())
    if (settled_[vertex] && double(metres) + double(cost_[vertex]) <= best.length) first = vertex;
  // Straight on past the first vertices where the robot can: the road bends at every crossing.
  for (std::uint32_t v = next_[first], hops = 0; v != kGoal && hops < kShortcutHops; v = next_[v], ++hops) {
    const Vec2 at = map.blocked.centre(roads_->cell(v));
    if (!map.segment_free(from.point(), at, map.padded)) break;
    const double through = (at - from.point()).norm() + double(cost_[v]);
    if (through < best.length) {
      best.length = through;
      first = v;
    }
  }
  if (with_vertices)
    for (std::uint32_t v = first, guard = 0; v != kGoal && guard < cost_.size(); v = next_[v], ++guard)
      best.vertices.push_back(v);
  return best;
}

std::size_t RoadField::bytes() const {
  return goal_.bytes() + cost_.size() * (sizeof(float) + sizeof(std::uint32_t) + 1) + open_.bytes();
}

std::vector<CellBox> road_corridor(const RoadAccess& from, const RoadField& to, const RoadField::Estimate& estimate,
                                   int margin) {
  const RoadMap& roads = to.roads();
  std::vector<int> clusters;
  const auto add = [&](int cluster) {
    if (cluster >= 0 && std::find(clusters.begin(), clusters.end(), cluster) == clusters.end()) clusters.push_back(cluster);
  };
  add(from.cluster());
  for (std::uint32_t v : estimate.vertices) add(roads.cluster_of(roads.cell(v)));
  add(to.goal().cluster());
  std::vector<CellBox> boxes;
  for (int cluster : clusters) {
    CellBox box = roads.cluster_box(cluster);
    box.low -= Cell(margin, margin);
    box.high += Cell(margin, margin);
    boxes.push_back(box);
  }
  return boxes;
}

} // namespace hemuro::physics
