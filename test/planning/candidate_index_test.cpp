// The directory's spatial index: whom an owner calls for a mission, checked
// against a linear scan over random fleets.

#include "planning/candidate_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

using namespace hemuro::planning;

namespace {

IndexedRobot robot(std::string name, double x, double y, Category c = Category::ugv, std::string model = "m") {
  IndexedRobot r;
  r.name = std::move(name);
  r.position = {x, y, 0};
  r.category = c;
  r.model = std::move(model);
  return r;
}

CandidateQuery near(double x, double y, std::size_t k) {
  CandidateQuery q;
  q.near = {x, y, 0};
  q.k = k;
  return q;
}

// What the index must give: every accepting robot that passes the filters, by rank then name.
std::vector<std::string> by_scan(const std::vector<IndexedRobot>& fleet, const CandidateIndex& index,
                                 const CandidateQuery& q) {
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& r : fleet)
    if (r.accepting && passes_filters(r, q)) ranked.push_back({index.rank(r, q), r.name});
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < std::min(q.k, ranked.size()); ++i) out.push_back(ranked[i].second);
  return out;
}

} // namespace

TEST(CandidateIndex, TheKNearestCapableRobotsBestFirst) {
  CandidateIndex index(10.0);
  index.upsert(robot("Far", 90, 90));
  index.upsert(robot("Near", 1, 1));
  index.upsert(robot("Mid", 20, 0));
  index.upsert(robot("Drone", 0, 0, Category::uav));
  auto q = near(0, 0, 2);
  q.categories = {Category::ugv};
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"Near", "Mid"}));
  EXPECT_EQ(index.capable(q), 3u);
  q.k = 10;
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"Near", "Mid", "Far"})) << "k past the fleet: all";
}

TEST(CandidateIndex, BroadcastCallsEveryLiveCapableRobotByNameBusyOrNot) {
  CandidateIndex index;
  auto busy = robot("B", 5, 5);
  busy.accepting = false;
  auto down = robot("C", 0, 0);
  down.alive = false;
  index.upsert(robot("Z", 50, 50));
  index.upsert(busy);
  index.upsert(down);
  index.upsert(robot("A", 70, 0, Category::ugv, "other"));
  EXPECT_EQ(index.candidates(near(0, 0, 0)), (std::vector<std::string>{"A", "B", "Z"}));
  auto q = near(0, 0, 0);
  q.models = {"m"};
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"B", "Z"}));
  EXPECT_EQ(index.candidates(near(0, 0, 5)), (std::vector<std::string>{"A", "Z"})) << "k > 0: accepting ones only";
}

TEST(CandidateIndex, WaitingCountsAgainstARobotAndMovesFollowTheRobot) {
  CandidateIndex index(10.0, 1.0);
  auto soon = robot("Soon", 1, 0);
  soon.free_at = 100.0;
  index.upsert(soon);
  index.upsert(robot("Idle", 30, 0));
  EXPECT_EQ(index.candidates(near(0, 0, 1)), (std::vector<std::string>{"Idle"}));
  auto q = near(0, 0, 1);
  q.now = 90.0;
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"Soon"})) << "10 s from free beats 30 m away";
  index.upsert(robot("Idle", -2, 0));
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"Idle"}));
  index.erase("Idle");
  EXPECT_EQ(index.candidates(q), (std::vector<std::string>{"Soon"}));
  EXPECT_EQ(index.size(), 1u);
}

TEST(CandidateIndex, AgreesWithALinearScanOnRandomFleets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> at(-20.0, 120.0), wait(0.0, 60.0);
  for (int trial = 0; trial < 20; ++trial) {
    CandidateIndex index(7.5);
    std::vector<IndexedRobot> fleet;
    for (int i = 0; i < 300; ++i) {
      auto r = robot("R" + std::to_string(i), at(rng), at(rng), i % 3 == 0 ? Category::uav : Category::ugv);
      r.free_at = wait(rng);
      r.accepting = i % 7 != 0;
      fleet.push_back(r);
      index.upsert(r);
    }
    for (int i = 0; i < 40; ++i) {  // some robots move, some leave
      auto& r = fleet[static_cast<std::size_t>(i * 5)];
      r.position = {at(rng), at(rng), 0};
      index.upsert(r);
    }
    index.erase("R1");
    fleet.erase(fleet.begin() + 1);
    for (std::size_t k : {1u, 4u, 16u}) {
      auto q = near(at(rng), at(rng), k);
      q.now = 10.0;
      if (trial % 2) q.categories = {Category::ugv};
      EXPECT_EQ(index.candidates(q), by_scan(fleet, index, q)) << "trial " << trial << ", k " << k;
    }
  }
}

TEST(CandidateIndex, CapableCountsFollowEveryUpsertAndEraseAsAScanWould) {
  CandidateIndex index;
  std::map<std::string, IndexedRobot> fleet;
  std::mt19937 rng(7);
  const std::vector<std::string> models = {"a", "b", "c"};
  for (int step = 0; step < 2000; ++step) {
    const std::string name = "R" + std::to_string(rng() % 40);
    if (rng() % 5 == 0) {
      index.erase(name);
      fleet.erase(name);
    } else {
      auto r = robot(name, rng() % 100, rng() % 100, rng() % 3 == 0 ? Category::uav : Category::ugv, models[rng() % 3]);
      r.alive = rng() % 4 != 0;
      index.upsert(r);
      fleet[name] = r;
    }
    CandidateQuery q = near(0, 0, 3);
    if (step % 2) q.categories = {Category::ugv};
    if (step % 3 == 0) q.models = {"a", "c"};
    std::size_t scanned = 0;
    for (const auto& [n, r] : fleet) scanned += passes_filters(r, q);
    ASSERT_EQ(index.capable(q), scanned) << "step " << step;
  }
}
