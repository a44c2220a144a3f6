#include "physics/navigation/path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hemuro::physics {
namespace {

constexpr double kSharpTurn = 0.25;   // [rad] a vertex turning more than this is a stop
constexpr double kStopReached = 0.03; // [m] a stop vertex closer than this is passed

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b, double& t) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  t = length2 > 1e-18 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

} // namespace

void PathFollower::start(const std::vector<Vec2>& points) {
  ++starts_;
  points_.assign(points.begin(), points.end());
  cumulative_.assign(points_.size(), 0.0);
  sharp_.assign(points_.size(), 0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    cumulative_[i] = cumulative_[i - 1] + (points_[i] - points_[i - 1]).norm();
  for (std::size_t i = 1; i + 1 < points_.size(); ++i) {
    const Vec2 in = points_[i] - points_[i - 1];
    const Vec2 out = points_[i + 1] - points_[i];
    if (in.norm() < 1e-9 || out.norm() < 1e-9) continue;
    const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
    sharp_[i] = turn > kSharpTurn ? 1 : 0;
  }
  segment_ = 0;
  progress_ = 0.0;
  stop_ = next_stop(0);
}

void PathFollower::clear() {
  points_.clear();
  cumulative_.clear();
  sharp_.clear();
  segment_ = stop_ = 0;
  progress_ = 0.0;
}

std::size_t PathFollower::next_stop(std::size_t after) const {
  for (std::size_t i = after + 1; i + 1 < points_.size(); ++i)
    if (sharp_[i]) return i;
  return points_.empty() ? 0 : points_.size() - 1;
}

Vec2 PathFollower::point_at(double arc) const {
  if (points_.size() < 2) return points_.empty() ? Vec2::Zero() : points_[0];
  std::size_t i = segment_;
  while (i + 2 < points_.size() && cumulative_[i + 1] < arc) ++i;
  const double span = cumulative_[i + 1] - cumulative_[i];
  const double t = span > 1e-12 ? std::clamp((arc - cumulative_[i]) / span, 0.0, 1.0) : 1.0;
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

PathGuidance PathFollower::update(const Vec2& position, double lookahead) {
  PathGuidance guidance;
  if (points_.empty()) return guidance;
  if (points_.size() == 1) {
    guidance.aim = points_[0];
    guidance.distance_to_stop = guidance.remaining = (points_[0] - position).norm();
    return guidance;
  }
  // Closest point on the segments up to the next stop; progress never decreases.
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_segment = segment_;
  double best_arc = progress_;
  for (std::size_t i = segment_; i < stop_ && i + 1 < points_.size(); ++i) {
    double t = 0.0;
    const double distance = segment_distance(position, points_[i], points_[i + 1], t);
    if (distance < best - 1e-12) {
      best = distance;
      best_segment = i;
      best_arc = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    }
  }
  if (best_arc >= progress_) {
    progress_ = best_arc;
    segment_ = best_segment;
  }
  const std::size_t last = points_.size() - 1;
  if (stop_ < last && (cumulative_[stop_] - progress_ < kStopReached || (points_[stop_] - position).norm() < kStopReached)) {
    progress_ = std::max(progress_, cumulative_[stop_]);
    segment_ = stop_;
    stop_ = next_stop(stop_);
  }
  const double stop_arc = cumulative_[stop_];
  guidance.aim = point_at(std::min(progress_ + lookahead, stop_arc));
  guidance.distance_to_stop = std::max(0.0, stop_arc - progress_);
  guidance.remaining = std::max(0.0, cumulative_[last] - progress_);
  return guidance;
}

} // namespace hemuro::physics
