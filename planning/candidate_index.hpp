#pragma once
// Whom an owner calls for a mission: the k robots that are capable (by the
// mission's filters), available or soon available, and near, from a spatial
// grid of the robots' last reported positions. The directory holds one and
// answers owners from it; an owner that calls everybody (k = 0) gets every
// live robot that passes the filters, as the thesis's broadcast did. Pure.

#include "planning/category.hpp"
#include "planning/position.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace hemuro::planning {

struct IndexedRobot {
  std::string name;
  Category category = Category::ugv;
  std::string model;
  Position position;        // [m] last reported
  bool alive = true;        // false: out of service (never called)
  bool accepting = true;    // it takes new work now or into its queue
  double free_at = 0.0;     // [s] when it expects to have done what it holds
};

struct CandidateQuery {
  Position near;                       // the mission's first goal [m]
  std::vector<Category> categories;    // empty: any
  std::vector<std::string> models;     // empty: any
  std::size_t k = 0;                   // 0: every live robot that passes the filters, by name
  double now = 0.0;                    // [s]
};

class CandidateIndex {
public:
  // cell: the grid's cell size [m]; wait_speed: metres a second of waiting is worth in the ranking [m/s].
  explicit CandidateIndex(double cell = 10.0, double wait_speed = 1.0);

  void upsert(const IndexedRobot& robot);
  void erase(const std::string& name);
  std::size_t size() const { return robots_.size(); }
  const IndexedRobot* find(const std::string& name) const;

  // The names to call, best first: distance to `near` plus the wait until the robot is free
  // (at wait_speed), ties by name; only accepting robots when k > 0.
  std::vector<std::string> candidates(const CandidateQuery& query) const;
  // Live robots that pass the query's filters, accepting or not: counted by kind (category, model),
  // not robot by robot, so that a fleet of thousands answers as fast as one of four.
  std::size_t capable(const CandidateQuery& query) const;

  double rank(const IndexedRobot& robot, const CandidateQuery& query) const;

private:
  using CellKey = std::uint64_t;
  CellKey cell_of(const Position& p) const;
  static CellKey key(std::int32_t cx, std::int32_t cy);
  void place(std::size_t slot);
  void unplace(std::size_t slot);
  void count(const IndexedRobot& robot, int delta);

  double cell_, wait_speed_;
  std::vector<IndexedRobot> slots_;                   // robots by slot (a freed slot is reused)
  std::vector<std::size_t> free_slots_;
  std::unordered_map<std::string, std::size_t> robots_;    // name -> slot
  std::unordered_map<CellKey, std::vector<std::size_t>> cells_;
  std::vector<CellKey> slot_cell_;
  std::int32_t min_x_ = 0, max_x_ = -1, min_y_ = 0, max_y_ = -1;  // cells ever occupied
  std::map<std::pair<Category, std::string>, std::size_t> alive_kinds_;  // live robots by (category, model)
};

bool passes_filters(const IndexedRobot& robot, const CandidateQuery& query);

} // namespace hemuro::planning
