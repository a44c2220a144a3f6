#pragma once
// A corridor graph over a large GroundMap, so that estimates and routes cost what the way is long,
// not what the world is wide (docs/design.md, "Physics"). The map is cut into square clusters; each
// stretch of a border between two clusters that a robot can cross (an entrance) has a crossing every
// few cells: two vertices, one on either side, joined by one step. The vertices of a cluster are
// joined by edges weighted with the length of the way between them inside it: the straight line
// where the robot can drive it, else the smoothed grid path. Built once per map and shared
// read-only by every run and thread of a process, through the compiled world.
//
// An estimate joins its start to the vertices of its cluster on the fine grid (RoadAccess) and its
// goal likewise; a goal's RoadField is a Dijkstra over the vertices (thousands, not the map's
// millions of cells). Its length is within a few per cent of the smoothed fine-grid route's
// (road_map_test measures it on the project's worlds); routes follow the fine grid inside the
// clusters the road passes (road_corridor).

#include "physics/navigation/grid_planner.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

namespace hemuro::physics {

struct RoadMapOptions {
  int cluster_cells = 64; // cells along a cluster's side
  int spacing = 16;       // cells between two crossings of one entrance
};

class RoadMap {
public:
  struct Edge {
    std::uint32_t vertex; // the other end
    float metres;
  };

  explicit RoadMap(std::shared_ptr<const GroundMap> map, RoadMapOptions options = {});

  const GroundMap& map() const { return *map_; }
  const RoadMapOptions& options() const { return options_; }
  int cluster_of(const Cell& cell) const;
  CellBox cluster_box(int cluster) const;
  std::size_t vertex_count() const { return cells_.size(); }
  std::size_t edge_count() const { return out_.size(); }
  const Cell& cell(std::uint32_t vertex) const { return cells_[vertex]; }
  std::span<const std::uint32_t> vertices_of(int cluster) const;
  std::span<const Edge> edges_from(std::uint32_t vertex) const; // Edge::vertex: where it leads
  std::span<const Edge> edges_to(std::uint32_t vertex) const;   // Edge::vertex: where it comes from
  float longest_edge() const { return longest_; } // [m]; every edge is at least one cell long
  std::size_t bytes() const;

private:
  std::shared_ptr<const GroundMap> map_;
  RoadMapOptions options_;
  int clusters_x_ = 0, clusters_y_ = 0;
  std::vector<Cell> cells_;                     // by vertex
  std::vector<std::uint32_t> cluster_first_;    // vertices of cluster c: cluster_vertices_[first[c] .. first[c + 1])
  std::vector<std::uint32_t> cluster_vertices_;
  std::vector<std::uint32_t> out_first_, in_first_; // by vertex, like cluster_first_
  std::vector<Edge> out_, in_;
  float longest_ = 0.0f;
};

// Dial's buckets over lengths [m]: exact for Dijkstra as long as a bucket is narrower than the shortest edge
// (no vertex popped from a bucket can make another of the same bucket shorter), and as fast as a stack.
class LengthBuckets {
public:
  LengthBuckets(double width, double longest_edge);
  bool empty() const { return size_ == 0; }
  void push(float length, std::uint32_t vertex);
  double lowest() const; // a bound below every length queued; call only when not empty
  std::pair<float, std::uint32_t> pop();
  std::size_t bytes() const { return ring_.size() * sizeof(ring_[0]) + size_ * sizeof(std::pair<float, std::uint32_t>); }

private:
  double width_;
  std::vector<std::vector<std::pair<float, std::uint32_t>>> ring_; // a power of two long
  std::uint64_t mask_ = 0;
  mutable std::uint64_t current_ = 0;
  std::size_t size_ = 0;
};

// The way between one point of a RoadMap's free space and the vertices of its cluster, on the fine
// grid: their lengths from the point (`towards`: from them to it): the straight line to those it can
// drive to straight, else the smoothed way of a search inside the cluster; and the length to another
// point of the same cluster. With `complete`, the search is made at once; else on first need, so an
// incomplete one is for one thread only.
class RoadAccess {
public:
  RoadAccess(const RoadMap& roads, const Vec2& point, bool towards, bool complete = false);

  const Vec2& point() const { return point_; }
  int cluster() const { return cluster_; }
  const std::vector<std::pair<std::uint32_t, float>>& vertices() const { return vertices_; } // (vertex, metres)
  // The length [m] between this point and `other`, inside the cluster; +inf when the cluster does not join them.
  double local_length(const Vec2& other) const;
  std::size_t bytes() const;

private:
  std::size_t local_index(const Cell& cell) const;
  void search() const; // the search inside the cluster, on first need


  const RoadMap* roads_;
  Vec2 point_;
  bool towards_;
  int cluster_ = -1;
  CellBox box_;
  mutable std::vector<std::uint32_t> cost_;  // by cell of the box [1/29 cell]; empty until searched
  mutable std::vector<std::int32_t> parent_; // by cell of the box: the next cell of the way back to the point, -1
  std::vector<std::pair<std::uint32_t, float>> vertices_;
};

// A goal's distances [m] from the vertices of a RoadMap, and the next vertex on the way: a Dijkstra
// from the goal over the vertices, settled as far as the estimates asked of it need (a start near the
// goal settles little of it), under a lock of its own, so that every run and thread shares one field.
class RoadField {
public:
  static constexpr std::uint32_t kGoal = std::numeric_limits<std::uint32_t>::max(); // the goal's cluster

  RoadField(std::shared_ptr<const RoadMap> roads, const Vec2& goal);

  const RoadMap& roads() const { return *roads_; }
  const RoadAccess& goal() const { return goal_; }
  // The way from `from` to the goal: the shorter of the way inside one cluster (when both are in it) and
  // through the best vertex of the start's cluster; the straight line when the robot can drive it.
  struct Estimate {
    double length = std::numeric_limits<double>::infinity(); // [m]; +inf: no way
    std::vector<std::uint32_t> vertices; // the road's vertices from the start's cluster on (empty: none)
  };
  Estimate estimate(const RoadAccess& from, bool with_vertices) const;
  std::size_t bytes() const;

private:
  // Settles vertices until every one of `wanted` is, or none left could give less than `bound`.
  void settle(const std::vector<std::pair<std::uint32_t, float>>& wanted, double& bound) const;

  std::shared_ptr<const RoadMap> roads_;
  RoadAccess goal_;
  mutable std::mutex mutex_;
  mutable std::vector<float> cost_;
  mutable std::vector<std::uint32_t> next_;
  mutable std::vector<std::uint8_t> settled_;
  mutable LengthBuckets open_;
};

// The cells a route of `estimate` may use: the clusters of the start, the goal and the vertices it passes, each
// grown by `margin` cells.
std::vector<CellBox> road_corridor(const RoadAccess& from, const RoadField& to, const RoadField::Estimate& estimate,
                                   int margin);

} // namespace hemuro::physics
