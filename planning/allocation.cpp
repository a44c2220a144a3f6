#include "planning/allocation.hpp"

#include "planning/assignment.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace hemuro::planning {

bool better_bid(const Bid& a, const Bid& b) {
  if (a.price != b.price) return a.price < b.price;
  return a.arrival < b.arrival;
}

namespace {

Ranking bids_by_mission(const AuctionRound& round) {
  Ranking ranking;
  for (const auto& m : round.missions) ranking[m];
  for (const auto& bid : round.bids) {
    auto it = ranking.find(bid.mission);
    if (it != ranking.end()) it->second.push_back(bid);
  }
  for (auto& [mission, bids] : ranking) std::stable_sort(bids.begin(), bids.end(), better_bid);
  return ranking;
}

class ContractNetAllocator final : public Allocator {
public:
  std::string_view name() const override { return "contract_net"; }
  Ranking rank(const AuctionRound& round) const override { return bids_by_mission(round); }
};

class JointAllocator final : public Allocator {
public:
  explicit JointAllocator(AllocatorOptions options) : options_(options) {}
  std::string_view name() const override { return "joint"; }

  Ranking rank(const AuctionRound& round) const override {
    Ranking ranking = bids_by_mission(round);
    std::vector<std::string> missions, bidders;
    for (const auto& [mission, bids] : ranking)
      if (!bids.empty()) missions.push_back(mission);
    {
      std::set<std::string> seen;
      for (const auto& mission : missions)
        for (const auto& bid : ranking[mission])
          if (seen.insert(bid.bidder).second) bidders.push_back(bid.bidder);
    }
    if (missions.empty()) return ranking;

    // Rows are the smaller side so that every row gets a column.
    const bool missions_are_rows = missions.size() <= bidders.size();
    const std::size_t rows = missions_are_rows ? missions.size() : bidders.size();
    const std::size_t cols = missions_are_rows ? bidders.size() : missions.size();
    auto waited = [&](const std::string& mission) {
      auto w = round.waiting.find(mission);
      return w == round.waiting.end() ? 0.0 : w->second;
    };
    double max_price = 0.0, max_bonus = 0.0;
    for (const auto& bid : round.bids) max_price = std::max(max_price, bid.price);
    for (const auto& m : missions) max_bonus = std::max(max_bonus, options_.aging * waited(m));
    std::set<std::string> needed_elsewhere;  // bidders of a scarce mission
    for (const auto& bid : round.bids)
      if (round.scarce.count(bid.mission)) needed_elsewhere.insert(bid.bidder);
    const double spare = options_.scarcity * max_price;
    auto sparing = [&](const Bid& bid) {
      return !round.scarce.count(bid.mission) && needed_elsewhere.count(bid.bidder) ? spare : 0.0;
    };
    max_price += max_bonus + spare;
    // A missing bid costs more than any assignment of real bids: cardinality first.
    const double missing = (max_price + 1.0) * static_cast<double>(rows + 1) * 4.0;
    std::vector<double> cost(rows * cols, missing);
    std::vector<std::vector<const Bid*>> bid_at(missions.size(), std::vector<const Bid*>(bidders.size(), nullptr));
    for (std::size_t m = 0; m < missions.size(); ++m) {
      for (const auto& bid : ranking[missions[m]]) {
        const std::size_t b = static_cast<std::size_t>(
          std::find(bidders.begin(), bidders.end(), bid.bidder) - bidders.begin());
        if (bid_at[m][b] && !better_bid(bid, *bid_at[m][b])) continue;
        bid_at[m][b] = &bid;
        // Ties between equal prices go to the earliest bid.
        const double c = bid.price + sparing(bid) + max_bonus - options_.aging * waited(missions[m]) +
                         1e-9 * static_cast<double>(bid.arrival);
        if (missions_are_rows) cost[m * cols + b] = c;
        else cost[b * cols + m] = c;
      }
    }
    const auto assigned = min_cost_assignment(cost, rows, cols);

    std::map<std::string, std::string> winner;  // mission -> bidder
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t m = missions_are_rows ? r : assigned[r];
      const std::size_t b = missions_are_rows ? assigned[r] : r;
      if (bid_at[m][b]) winner[missions[m]] = bidders[b];
    }
    std::set<std::string> taken;
    for (const auto& [mission, bidder] : winner) taken.insert(bidder);
    for (auto& [mission, bids] : ranking) {
      auto w = winner.find(mission);
      // Its own winner first, then the bidders no other mission of the round holds.
      std::vector<Bid> ordered;
      for (const auto& bid : bids)
        if (w != winner.end() && bid.bidder == w->second) ordered.push_back(bid);
      for (const auto& bid : bids)
        if (!taken.count(bid.bidder)) ordered.push_back(bid);
      bids = std::move(ordered);
    }
    return ranking;
  }

private:
  AllocatorOptions options_;
};

// Sequential single-item auction: the round's missions one at a time, the scarcest first (fewest
// robots capable of it, then fewest bids, then the longest waiting), each to the bidder that would
// finish it first, counting what it holds (Bid::wait) and what it won earlier in the round: the cost
// of appending the mission to that robot's schedule.
class SsiAllocator final : public Allocator {
public:
  std::string_view name() const override { return "ssi"; }

  Ranking rank(const AuctionRound& round) const override {
    Ranking ranking = bids_by_mission(round);
    auto get = [](const auto& map, const std::string& key, auto fallback) {
      auto it = map.find(key);
      return it == map.end() ? fallback : it->second;
    };
    std::vector<std::string> order;
    for (const auto& [mission, bids] : ranking) order.push_back(mission);
    std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
      const auto ca = get(round.capable, a, std::uint32_t{0}), cb = get(round.capable, b, std::uint32_t{0});
      if (ca != cb && ca > 0 && cb > 0) return ca < cb;
      if (ranking[a].size() != ranking[b].size()) return ranking[a].size() < ranking[b].size();
      return get(round.waiting, a, 0.0) > get(round.waiting, b, 0.0);
    });
    std::map<std::string, double> won;  // bidder -> [s] of missions it won earlier in the round
    for (const auto& mission : order) {
      auto& bids = ranking[mission];
      auto finish = [&](const Bid& bid) { return bid.wait + get(won, bid.bidder, 0.0) + bid.duration; };
      std::stable_sort(bids.begin(), bids.end(), [&](const Bid& a, const Bid& b) {
        const double fa = finish(a), fb = finish(b);
        return fa != fb ? fa < fb : better_bid(a, b);
      });
      if (!bids.empty()) won[bids.front().bidder] += bids.front().duration;
    }
    return ranking;
  }
};

} // namespace

std::unique_ptr<Allocator> make_allocator(std::string_view name, AllocatorOptions options) {
  if (name == "contract_net") return std::make_unique<ContractNetAllocator>();
  if (name == "joint") return std::make_unique<JointAllocator>(options);
  if (name == "ssi") return std::make_unique<SsiAllocator>();
  throw std::invalid_argument("unknown allocator '" + std::string{name} + "' (known: contract_net, joint, ssi)");
}

std::vector<std::string> allocator_names() { return {"contract_net", "joint", "ssi"}; }

} // namespace hemuro::planning
