#pragma once
// Allocation policies: how a mission owner turns the bids of one auction
// round into an ordered list of candidates per mission. The owner awards the
// first candidate and falls back to the next when one declines. Pure.

#include <cstdint>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::planning {

struct Bid {
  std::string mission;
  std::string bidder;
  double price = 0.0;
  double energy = 0.0;       // [battery %] estimated
  double duration = 0.0;     // [s] estimated
  std::uint64_t arrival = 0; // order of arrival at the owner: lower is earlier
  double wait = 0.0;         // [s] before the bidder could begin (what it holds before)
};

// The missions whose bidding windows closed together, and all their bids.
struct AuctionRound {
  std::vector<std::string> missions;
  std::vector<Bid> bids;
  std::map<std::string, double> waiting;  // [s] since each mission was first offered (absent: 0)
  std::map<std::string, std::uint32_t> capable;  // robots that may do each mission, busy or not (absent: unknown)
  std::set<std::string> scarce;  // missions some robot of the fleet can never do (it said so)
};

struct AllocatorOptions {
  double aging = 0.1;  // joint: price units a mission gains per second it has waited, so that none starves
  // joint: a robot that bid for a scarce mission of the round pays this many times the round's highest
  // price on the others, so that what only few can do does not wait behind what anyone can; 0: off.
  double scarcity = 1.0;
};

// mission -> candidates, best first (missions without bids map to an empty list).
using Ranking = std::map<std::string, std::vector<Bid>>;

class Allocator {
public:
  virtual ~Allocator() = default;
  virtual std::string_view name() const = 0;
  virtual Ranking rank(const AuctionRound& round) const = 0;
};

// "contract_net": the thesis's rule, each mission on its own: lowest price
//   first, ties to the earliest bid.
// "joint": the missions of a round together: an assignment of at most one
//   mission per robot that first maximises the number of missions assigned,
//   then minimises the sum of (price - aging * waiting time) (Hungarian
//   method), so that cheap new missions do not starve old ones; each mission's list
//   starts with its assigned robot, then by price the bidders that no other
//   mission of the round was assigned (never a robot that is about to be
//   busy). Solves the thesis's mission1/mission2 example. A robot that bid for a scarce mission
//   (AuctionRound::scarce) takes one of those before any other (AllocatorOptions::scarcity).
// "ssi": a sequential single-item auction over the round, the scarcest mission first (fewest
//   capable robots), each to the bidder that would finish it first, counting what the bidder holds
//   (Bid::wait, with a queue) and what it won earlier in the round (its insertion cost at the end of
//   its schedule); then the others by that finish time.
std::unique_ptr<Allocator> make_allocator(std::string_view name, AllocatorOptions options = {}); // throws std::invalid_argument
std::vector<std::string> allocator_names();

// Bids ordered by (price, arrival): the thesis's winner selection.
bool better_bid(const Bid& a, const Bid& b);

} // namespace hemuro::planning
