#include "planning/candidate_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hemuro::planning {

bool passes_filters(const IndexedRobot& r, const CandidateQuery& q) {
  if (!r.alive) return false;
  if (!q.categories.empty() && std::find(q.categories.begin(), q.categories.end(), r.category) == q.categories.end())
    return false;
  return q.models.empty() || std::find(q.models.begin(), q.models.end(), r.model) != q.models.end();
}

CandidateIndex::CandidateIndex(double cell, double wait_speed)
  : cell_(cell > 0 ? cell : 10.0), wait_speed_(wait_speed) {}

CandidateIndex::CellKey CandidateIndex::key(std::int32_t cx, std::int32_t cy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) | static_cast<std::uint32_t>(cy);
}

namespace {
std::int32_t cell_coord(double v, double cell) {
  const double c = std::floor(v / cell);
  return static_cast<std::int32_t>(std::clamp(c, -1e9, 1e9));
}
} // namespace

CandidateIndex::CellKey CandidateIndex::cell_of(const Position& p) const {
  return key(cell_coord(p.x, cell_), cell_coord(p.y, cell_));
}

void CandidateIndex::place(std::size_t slot) {
  const Position& p = slots_[slot].position;
  const std::int32_t cx = cell_coord(p.x, cell_), cy = cell_coord(p.y, cell_);
  const CellKey k = key(cx, cy);
  cells_[k].push_back(slot);
  slot_cell_[slot] = k;
  if (max_x_ < min_x_) {
    min_x_ = max_x_ = cx;
    min_y_ = max_y_ = cy;
  }
  min_x_ = std::min(min_x_, cx);
  max_x_ = std::max(max_x_, cx);
  min_y_ = std::min(min_y_, cy);
  max_y_ = std::max(max_y_, cy);
}

void CandidateIndex::unplace(std::size_t slot) {
  auto it = cells_.find(slot_cell_[slot]);
  if (it == cells_.end()) return;
  auto& v = it->second;
  v.erase(std::remove(v.begin(), v.end(), slot), v.end());
  if (v.empty()) cells_.erase(it);
}

void CandidateIndex::count(const IndexedRobot& robot, int delta) {
  if (!robot.alive) return;
  auto it = alive_kinds_.try_emplace({robot.category, robot.model}, 0).first;
  it->second = static_cast<std::size_t>(static_cast<long long>(it->second) + delta);
  if (it->second == 0) alive_kinds_.erase(it);
}

void CandidateIndex::upsert(const IndexedRobot& robot) {
  auto found = robots_.find(robot.name);
  count(robot, +1);
  if (found == robots_.end()) {
    std::size_t slot;
    if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.pop_back();
      slots_[slot] = robot;
    } else {
      slot = slots_.size();
      slots_.push_back(robot);
      slot_cell_.push_back(0);
    }
    robots_.emplace(robot.name, slot);
    place(slot);
    return;
  }
  const std::size_t slot = found->second;
  count(slots_[slot], -1);
  const bool moved = cell_of(robot.position) != slot_cell_[slot];
  if (moved) unplace(slot);
  slots_[slot] = robot;
  if (moved) place(slot);
}

void CandidateIndex::erase(const std::string& name) {
  auto found = robots_.find(name);
  if (found == robots_.end()) return;
  unplace(found->second);
  count(slots_[found->second], -1);
  free_slots_.push_back(found->second);
  slots_[found->second] = IndexedRobot{};
  robots_.erase(found);
}

const IndexedRobot* CandidateIndex::find(const std::string& name) const {
  auto found = robots_.find(name);
  return found == robots_.end() ? nullptr : &slots_[found->second];
}

double CandidateIndex::rank(const IndexedRobot& r, const CandidateQuery& q) const {
  return distance_2d(r.position, q.near) + wait_speed_ * std::max(0.0, r.free_at - q.now);
}

std::size_t CandidateIndex::capable(const CandidateQuery& query) const {
  std::size_t n = 0;
  IndexedRobot kind;
  for (const auto& [category_model, live] : alive_kinds_) {
    kind.category = category_model.first;
    kind.model = category_model.second;
    if (passes_filters(kind, query)) n += live;
  }
  return n;
}

std::vector<std::string> CandidateIndex::candidates(const CandidateQuery& query) const {
  std::vector<std::string> out;
  if (query.k == 0) {
    for (const auto& [name, slot] : robots_)
      if (passes_filters(slots_[slot], query)) out.push_back(name);
    std::sort(out.begin(), out.end());
    return out;
  }
  if (robots_.empty()) return out;
  // Rings of cells around the query's cell: a robot in ring r is at least (r - 1) cells away,
  // and its rank is at least its distance, so the search stops once k ranks beat that bound.
  using Ranked = std::pair<double, const std::string*>;
  std::vector<Ranked> best;
  auto worse = [](const Ranked& a, const Ranked& b) { return a.first != b.first ? a.first < b.first : *a.second < *b.second; };
  const std::int32_t qx = cell_coord(query.near.x, cell_), qy = cell_coord(query.near.y, cell_);
  const std::int64_t reach = std::max<std::int64_t>({std::int64_t{qx} - min_x_, std::int64_t{max_x_} - qx,
                                                     std::int64_t{qy} - min_y_, std::int64_t{max_y_} - qy, 0});
  auto visit = [&](std::int32_t cx, std::int32_t cy) {
    auto it = cells_.find(key(cx, cy));
    if (it == cells_.end()) return;
    for (std::size_t slot : it->second) {
      const IndexedRobot& r = slots_[slot];
      if (!r.accepting || !passes_filters(r, query)) continue;
      Ranked entry{rank(r, query), &r.name};
      if (best.size() < query.k) {
        best.push_back(entry);
        std::push_heap(best.begin(), best.end(), worse);
      } else if (worse(entry, best.front())) {
        std::pop_heap(best.begin(), best.end(), worse);
        best.back() = entry;
        std::push_heap(best.begin(), best.end(), worse);
      }
    }
  };
  for (std::int64_t ring = 0; ring <= reach; ++ring) {
    if (best.size() == query.k && best.front().first <= static_cast<double>(ring - 1) * cell_) break;
    const std::int32_t r = static_cast<std::int32_t>(ring);
    if (r == 0) {
      visit(qx, qy);
      continue;
    }
    for (std::int32_t d = -r; d <= r; ++d) {
      visit(qx + d, qy - r);
      visit(qx + d, qy + r);
    }
    for (std::int32_t d = -r + 1; d <= r - 1; ++d) {
      visit(qx - r, qy + d);
      visit(qx + r, qy + d);
    }
  }
  std::sort(best.begin(), best.end(), worse);
  for (const auto& [rank_value, name] : best) out.push_back(*name);
  return out;
}

} // namespace hemuro::planning
