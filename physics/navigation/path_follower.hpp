#pragma once
// Tracks a planned 2-D polyline: where the robot is along it (arc length, never
// backwards), the look-ahead point to steer at, and where it must stop. At a
// sharp vertex the look-ahead does not pass the vertex: the robot slows to a
// stop there and turns in place, so it does not cut the corner.

#include "physics/navigation/drive_controller.hpp"

#include <cstdint>
#include <vector>

namespace hemuro::physics {

struct PathGuidance {
  Vec2 aim = Vec2::Zero();       // look-ahead point, world frame [m]
  double distance_to_stop = 0.0; // [m] along the path to the next sharp vertex or the end
  double remaining = 0.0;        // [m] along the path to the end
};

class PathFollower {
public:
  // Copies `points` (world frame [m]); no allocation once the buffers are large enough.
  void start(const std::vector<Vec2>& points);
  void clear();
  bool empty() const { return points_.empty(); }

  PathGuidance update(const Vec2& position, double lookahead);

  const std::vector<Vec2>& points() const { return points_; }
  const Vec2& goal() const { return points_.back(); }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); } // [m]
  double progress() const { return progress_; }                                     // [m] along the path
  std::size_t segment() const { return segment_; } // the robot is on points()[segment()] -> points()[segment() + 1]
  std::uint64_t starts() const { return starts_; } // paths it was given so far

private:
  Vec2 point_at(double arc) const;
  std::size_t next_stop(std::size_t after) const;

  std::vector<Vec2> points_;
  std::vector<double> cumulative_; // [m] arc length at each point
  std::vector<std::uint8_t> sharp_; // 1 at vertices the robot must stop at
  std::size_t segment_ = 0;         // current segment: points_[segment_] -> points_[segment_ + 1]
  std::size_t stop_ = 0;            // index of the next stop vertex
  double progress_ = 0.0;           // [m]
  std::uint64_t starts_ = 0;
};

} // namespace hemuro::physics
