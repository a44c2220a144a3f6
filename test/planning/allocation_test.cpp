#include "planning/allocation.hpp"
#include "planning/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace hemuro::planning;

namespace {

Bid bid(std::string mission, std::string bidder, double price, std::uint64_t arrival) {
  return Bid{std::move(mission), std::move(bidder), price, 0, 0, arrival};
}

std::vector<std::string> bidders(const std::vector<Bid>& bids) {
  std::vector<std::string> out;
  for (const auto& b : bids) out.push_back(b.bidder);
  return out;
}

} // namespace

TEST(ContractNet, LowestPriceWinsAndTiesGoToTheEarliestBid) {
  auto alloc = make_allocator("contract_net");
  AuctionRound round{{"M1"}, {bid("M1", "late", 2.0, 3), bid("M1", "cheap", 1.0, 2), bid("M1", "early", 2.0, 1)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(bidders(r.at("M1")), (std::vector<std::string>{"cheap", "early", "late"}));
}

TEST(ContractNet, FallbackOrderIsTheRestOfTheBidsAndNoBidsMeansReoffer) {
  auto alloc = make_allocator("contract_net");
  AuctionRound round{{"M1", "M2"}, {bid("M1", "a", 3.0, 1), bid("M1", "b", 1.0, 2)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(bidders(r.at("M1")), (std::vector<std::string>{"b", "a"}));
  ASSERT_EQ(r.count("M2"), 1u);
  EXPECT_TRUE(r.at("M2").empty()) << "a mission without bids is re-offered by the owner";
}

TEST(ContractNet, MakesTheThesisLocalMistake) {
  // Thesis 6: robot1 can do both missions and is cheapest for both; robot2 only mission2.
  auto alloc = make_allocator("contract_net");
  AuctionRound round{{"mission1", "mission2"},
                     {bid("mission1", "robot1", 2.0, 1), bid("mission2", "robot1", 1.0, 2), bid("mission2", "robot2", 1.5, 3)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(r.at("mission1").front().bidder, "robot1");
  EXPECT_EQ(r.at("mission2").front().bidder, "robot1") << "both awards go to robot1; one must be refused";
}

TEST(Joint, FallbackSkipsRobotsAssignedElsewhere) {
  auto alloc = make_allocator("joint");
  AuctionRound round{{"A", "B"},
                     {bid("A", "r1", 1.0, 1), bid("A", "r2", 2.0, 2), bid("A", "r3", 3.0, 3), bid("B", "r2", 1.0, 4)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(bidders(r.at("A")), (std::vector<std::string>{"r1", "r3"}));
  EXPECT_EQ(bidders(r.at("B")), (std::vector<std::string>{"r2"}));
}

TEST(Joint, SolvesTheThesisMission1Mission2Example) {
  auto alloc = make_allocator("joint");
  AuctionRound round{{"mission1", "mission2"},
                     {bid("mission1", "robot1", 2.0, 1), bid("mission2", "robot1", 1.0, 2), bid("mission2", "robot2", 1.5, 3)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(r.at("mission1").front().bidder, "robot1");
  EXPECT_EQ(bidders(r.at("mission2")), (std::vector<std::string>{"robot2"})) << "robot1 is busy with mission1";
}

TEST(Joint, MinimisesTheSumOfPricesAndBreaksTiesByArrival) {
  auto alloc = make_allocator("joint");
  AuctionRound round{{"A", "B"},
                     {bid("A", "r1", 1.0, 1), bid("A", "r2", 2.0, 2), bid("B", "r1", 1.5, 3), bid("B", "r2", 4.0, 4)}};
  // r1->A, r2->B costs 5.0; r1->B, r2->A costs 3.5.
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(r.at("A").front().bidder, "r2");
  EXPECT_EQ(r.at("B").front().bidder, "r1");

  AuctionRound tie{{"A"}, {bid("A", "second", 1.0, 9), bid("A", "first", 1.0, 4)}};
  EXPECT_EQ(alloc->rank(tie).at("A").front().bidder, "first");
}

TEST(Joint, MoreMissionsThanRobotsLeavesTheCheapestCoverage) {
  auto alloc = make_allocator("joint");
  AuctionRound round{{"A", "B", "C"}, {bid("A", "r1", 5.0, 1), bid("B", "r1", 1.0, 2), bid("C", "r1", 3.0, 3)}};
  const Ranking r = alloc->rank(round);
  EXPECT_EQ(r.at("B").front().bidder, "r1");
  EXPECT_TRUE(r.at("A").empty()) << "r1 goes to B: A waits for the next offer instead of a refusal";
  EXPECT_TRUE(r.at("C").empty());
}

TEST(Joint, AgingServesAMissionThatHasWaitedBeforeACheaperNewOne) {
  AuctionRound round{{"old", "new"}, {bid("old", "r1", 5.0, 1), bid("new", "r1", 1.0, 2)}, {{"old", 60.0}, {"new", 0.0}}};
  EXPECT_EQ(make_allocator("joint", {0.0})->rank(round).at("new").front().bidder, "r1") << "no aging: cheapest";
  const Ranking aged = make_allocator("joint", {0.1})->rank(round);
  EXPECT_EQ(aged.at("old").front().bidder, "r1") << "60 s of waiting outweighs 4 price units";
  EXPECT_TRUE(aged.at("new").empty());
}

TEST(Joint, ARobotThatCanDoAScarceMissionTakesItBeforeOneAnyoneCanDo) {
  // A P3DX, free alone, bids for a cheap inspection anyone can do and a big delivery only P3DXs can.
  AuctionRound round{{"Inspect", "Big"}, {bid("Inspect", "P3dx", 1.0, 1), bid("Big", "P3dx", 4.0, 2)}};
  EXPECT_EQ(make_allocator("joint")->rank(round).at("Inspect").front().bidder, "P3dx") << "nothing scarce: cheapest";
  round.scarce = {"Big"};
  const Ranking r = make_allocator("joint")->rank(round);
  EXPECT_EQ(bidders(r.at("Big")), (std::vector<std::string>{"P3dx"}));
  EXPECT_TRUE(r.at("Inspect").empty());
  EXPECT_EQ(make_allocator("joint", {0.1, 0.0})->rank(round).at("Inspect").front().bidder, "P3dx") << "scarcity off";
  // Cardinality still comes first: with a second robot for the inspection, both are assigned.
  round.bids.push_back(bid("Inspect", "Rosbot", 2.5, 3));
  const Ranking both = make_allocator("joint")->rank(round);
  EXPECT_EQ(both.at("Big").front().bidder, "P3dx");
  EXPECT_EQ(both.at("Inspect").front().bidder, "Rosbot");
}

TEST(Allocators, UnknownNameIsAnError) { EXPECT_THROW(make_allocator("greedy"), std::invalid_argument); }

TEST(Assignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t rows = 1 + trial % 4, cols = rows + trial % 3;
    std::vector<double> cost(rows * cols);
    for (auto& c : cost) c = u(rng);
    const auto got = min_cost_assignment(cost, rows, cols);
    double got_sum = 0;
    for (std::size_t r = 0; r < rows; ++r) got_sum += cost[r * cols + got[r]];
    std::vector<std::size_t> perm(cols);
    for (std::size_t i = 0; i < cols; ++i) perm[i] = i;
    double best = 1e18;
    do {
      double s = 0;
      for (std::size_t r = 0; r < rows; ++r) s += cost[r * cols + perm[r]];
      best = std::min(best, s);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(got_sum, best, 1e-9) << "trial " << trial;
  }
}

TEST(Joint, NeverCostsMoreThanContractNetOnConflictFreeRounds) {
  // Property (rmf_task style): the optimal assignment's total is at most the
  // greedy per-mission choice whenever the greedy choice is itself feasible.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.5, 5);
  auto joint = make_allocator("joint");
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    AuctionRound round;
    std::uint64_t arrival = 0;
    for (int m = 0; m < 3; ++m) {
      round.missions.push_back("M" + std::to_string(m));
      for (int r = 0; r < 4; ++r) round.bids.push_back(bid("M" + std::to_string(m), "R" + std::to_string(r), u(rng), arrival++));
    }
    const Ranking greedy = make_allocator("contract_net")->rank(round);
    std::set<std::string> used;
    double greedy_sum = 0;
    bool feasible = true;
    for (const auto& [m, bids] : greedy) {
      feasible &= used.insert(bids.front().bidder).second;
      greedy_sum += bids.front().price;
    }
    if (!feasible) continue;
    ++compared;
    double joint_sum = 0;
    for (const auto& [m, bids] : joint->rank(round)) joint_sum += bids.front().price;
    EXPECT_LE(joint_sum, greedy_sum + 1e-6);
  }
  EXPECT_GT(compared, 10);
}

// -- ssi --

namespace {
Bid timed(std::string mission, std::string bidder, double duration, double wait, std::uint64_t arrival) {
  Bid b{std::move(mission), std::move(bidder), 0.5, 0, duration, arrival, wait};
  return b;
}
} // namespace

TEST(Ssi, TheScarceMissionChoosesFirstAndEachBidderCarriesWhatItWon) {
  auto alloc = make_allocator("ssi");
  EXPECT_EQ(alloc->name(), "ssi");
  AuctionRound round;
  round.missions = {"Anyone", "OnlyP3dx"};
  // P3DX is quicker at both; only a P3DX can carry the big sample.
  round.bids = {timed("Anyone", "P3dx", 30, 0, 0), timed("Anyone", "Rosbot", 40, 0, 1),
                timed("OnlyP3dx", "P3dx", 50, 0, 2)};
  round.capable = {{"Anyone", 2}, {"OnlyP3dx", 1}};
  const auto r = alloc->rank(round);
  EXPECT_EQ(bidders(r.at("OnlyP3dx")), (std::vector<std::string>{"P3dx"}));
  EXPECT_EQ(bidders(r.at("Anyone")), (std::vector<std::string>{"Rosbot", "P3dx"}))
    << "P3dx would finish it at 80 s behind the big sample, Rosbot at 40 s";
  // contract_net (lowest price first, equal prices: earliest) gives P3dx both.
  EXPECT_EQ(make_allocator("contract_net")->rank(round).at("Anyone").front().bidder, "P3dx");
}

TEST(Ssi, WhatARobotHoldsCountsAgainstItsBid) {
  auto alloc = make_allocator("ssi");
  AuctionRound round;
  round.missions = {"M"};
  round.bids = {timed("M", "Busy", 10, 100, 0), timed("M", "Free", 50, 0, 1)};
  EXPECT_EQ(bidders(alloc->rank(round).at("M")), (std::vector<std::string>{"Free", "Busy"}));
  round.bids[0].wait = 20;
  EXPECT_EQ(bidders(alloc->rank(round).at("M")), (std::vector<std::string>{"Busy", "Free"}));
}
