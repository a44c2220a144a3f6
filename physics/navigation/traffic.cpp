#include "physics/navigation/traffic.hpp"

#include <algorithm>
#include <cmath>

namespace hemuro::physics {
namespace {

constexpr double kSample = 0.05;      // [m] along a trail
constexpr double kApproachTrail = 0.01;  // [m] already within reach of a trail: any approach is a conflict
constexpr double kApproachPoint = 0.1;   // [m] already close to a standing robot: only getting this much nearer is
constexpr double kTie = 0.1;          // [m] conflict arcs closer than this are a tie
constexpr double kGuardReach = 0.03;  // [m] beyond the sum of radii; above BulletWorld's guard

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 1e-18 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double trail_distance(const Vec2& p, const TrafficAgent& agent, bool whole_trail) {
  if (!whole_trail || agent.trail_size < 2) return (p - agent.position).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < agent.trail_size; ++i)
    best = std::min(best, segment_distance(p, agent.trail[i - 1], agent.trail[i]));
  return best;
}

} // namespace

void set_trail(TrafficAgent& agent, const PathFollower& path, double length) {
  agent.trail[0] = agent.position;
  agent.trail_size = 1;
  const std::vector<Vec2>& points = path.points();
  if (points.empty()) return;
  // Along the path from the point it is at, until `length` is used up.
  Vec2 at = agent.position;
  double left = length;
  for (std::size_t i = path.segment() + 1; i < points.size() && left > 0.0 && agent.trail_size < kTrailCapacity; ++i) {
    const Vec2 next = points[i];
    const double piece = (next - at).norm();
    if (piece < 1e-9) continue;
    const Vec2 end = piece > left ? Vec2(at + (next - at) * (left / piece)) : next;
    agent.trail[agent.trail_size++] = end;
    left -= std::min(piece, left);
    at = end;
  }
}

double conflict_arc(const TrafficAgent& me, const TrafficAgent& other, bool other_trail, double safety) {
  if (!me.on_ground || !other.on_ground) return std::numeric_limits<double>::infinity();
  const double reach = me.radius + other.radius + safety;
  const double now = trail_distance(me.position, other, other_trail);
  // Never nearer than the guard lets it come: a trail that does is in conflict however close the robots already are.
  const double limit = std::max(std::min(reach, now - (other_trail ? kApproachTrail : kApproachPoint)),
                                me.radius + other.radius + kGuardReach);
  double arc = 0.0;
  for (std::size_t i = 1; i < me.trail_size; ++i) {
    const Vec2 a = me.trail[i - 1];
    const Vec2 b = me.trail[i];
    const double piece = (b - a).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(piece / kSample)));
    for (int s = 1; s <= samples; ++s) {
      const double t = static_cast<double>(s) / samples;
      if (trail_distance(a + t * (b - a), other, other_trail) < limit) return arc + t * piece;
    }
    arc += piece;
  }
  return std::numeric_limits<double>::infinity();
}

bool gives_way(std::size_t me, std::size_t other, double my_arc, double other_arc) {
  if (std::isinf(other_arc)) return true; // the other does not see me: I keep off its way
  if (std::abs(my_arc - other_arc) <= kTie) return me > other;
  return my_arc > other_arc;
}

std::size_t cycle_victim(const std::vector<std::size_t>& cycle) {
  return cycle.empty() ? kNoRobot : *std::max_element(cycle.begin(), cycle.end());
}

namespace {

bool blocks_move(const std::vector<TrafficAgent>& agents, std::size_t self, std::size_t j, const Vec2& next,
                 double guard) {
  const TrafficAgent& me = agents[self];
  if (j == self || !agents[j].on_ground) return false;
  const double limit = me.radius + agents[j].radius + guard;
  const double after = (agents[j].position - next).norm();
  return after < limit && after < (agents[j].position - me.position).norm();
}

} // namespace

std::size_t move_blocker(const std::vector<TrafficAgent>& agents, std::size_t self, const Vec2& next, double guard) {
  if (!agents[self].on_ground) return kNoRobot;
  for (std::size_t j = 0; j < agents.size(); ++j)
    if (blocks_move(agents, self, j, next, guard)) return j;
  return kNoRobot;
}

std::size_t move_blocker(const std::vector<TrafficAgent>& agents, const TrafficIndex& index, std::size_t self,
                         const Vec2& next, double guard, std::vector<std::size_t>& scratch) {
  const TrafficAgent& me = agents[self];
  if (!me.on_ground) return kNoRobot;
  // Whoever is within reach of `next` has its position, so its trail box, that near.
  const double reach = me.radius + guard;
  index.near(Eigen::AlignedBox2d(next - Vec2::Constant(reach), next + Vec2::Constant(reach)), scratch);
  for (std::size_t j : scratch)
    if (blocks_move(agents, self, j, next, guard)) return j;
  return kNoRobot;
}

Eigen::AlignedBox2d trail_box(const TrafficAgent& agent) {
  Eigen::AlignedBox2d box(agent.position);
  for (std::size_t i = 0; i < agent.trail_size; ++i) box.extend(agent.trail[i]);
  box.min() -= Vec2::Constant(agent.radius);
  box.max() += Vec2::Constant(agent.radius);
  return box;
}

void TrafficIndex::update(std::size_t index, const TrafficAgent& agent) {
  if (index >= entries_.size()) {
    entries_.resize(index + 1);
    seen_.resize(index + 1, 0);
  }
  Entry& entry = entries_[index];
  entry.box = trail_box(agent);
  const long x0 = static_cast<long>(std::floor(entry.box.min().x() / cell_));
  const long y0 = static_cast<long>(std::floor(entry.box.min().y() / cell_));
  const long x1 = static_cast<long>(std::floor(entry.box.max().x() / cell_));
  const long y1 = static_cast<long>(std::floor(entry.box.max().y() / cell_));
  if (x0 == entry.x0 && y0 == entry.y0 && x1 == entry.x1 && y1 == entry.y1) return;
  const auto me = static_cast<std::uint32_t>(index);
  for (long y = entry.y0; y <= entry.y1; ++y)
    for (long x = entry.x0; x <= entry.x1; ++x) {
      auto& members = cells_[key(x, y)];
      members.erase(std::find(members.begin(), members.end(), me));
    }
  for (long y = y0; y <= y1; ++y)
    for (long x = x0; x <= x1; ++x) cells_[key(x, y)].push_back(me);
  entry.x0 = x0, entry.y0 = y0, entry.x1 = x1, entry.y1 = y1;
}

void TrafficIndex::near(const Eigen::AlignedBox2d& box, std::vector<std::size_t>& out) const {
  out.clear();
  if (++query_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0);
    query_ = 1;
  }
  const long x0 = static_cast<long>(std::floor(box.min().x() / cell_));
  const long y0 = static_cast<long>(std::floor(box.min().y() / cell_));
  const long x1 = static_cast<long>(std::floor(box.max().x() / cell_));
  const long y1 = static_cast<long>(std::floor(box.max().y() / cell_));
  for (long y = y0; y <= y1; ++y)
    for (long x = x0; x <= x1; ++x) {
      const auto found = cells_.find(key(x, y));
      if (found == cells_.end()) continue;
      for (std::uint32_t j : found->second) {
        if (seen_[j] == query_) continue;
        seen_[j] = query_;
        if (entries_[j].box.intersects(box)) out.push_back(j);
      }
    }
  std::sort(out.begin(), out.end());
}

} // namespace hemuro::physics
