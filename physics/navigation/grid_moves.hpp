#pragma once
// The eight moves of the ground searches on a GroundMap's padded grid (A*, goal fields, the road
// map's cluster searches), and which of them a robot may make: onto a free cell, a diagonal only
// past two free cells. A map of a footprint that is no circle (GroundMap::headings) allows a move
// only where the footprint fits, at the move's heading, at both of its ends, and charges
// kBandPenalty times the step for a move into a cell where the footprint fits at some headings only.

#include "physics/navigation/grid_planner.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace hemuro::physics::detail {

// Straight moves first (the order fixes every tie): +x, -x, +y, -y, then (+1, +1), (-1, +1), (+1, -1), (-1, -1).
constexpr int kMoveDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kMoveDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr int kOppositeMove[8] = {1, 0, 3, 2, 7, 6, 5, 4};

struct Moves {
  std::array<std::ptrdiff_t, 8> offset;
  std::array<std::ptrdiff_t, 8> side_a, side_b; // diagonal moves: the two cells cut past (0: none)
  std::array<std::uint32_t, 8> cost;            // [1/29 cell]

  explicit Moves(int stride) {
    for (int k = 0; k < 8; ++k) {
      offset[k] = kMoveDx[k] + static_cast<std::ptrdiff_t>(kMoveDy[k]) * stride;
      const bool diagonal = kMoveDx[k] != 0 && kMoveDy[k] != 0;
      side_a[k] = diagonal ? kMoveDx[k] : 0;
      side_b[k] = diagonal ? static_cast<std::ptrdiff_t>(kMoveDy[k]) * stride : 0;
      cost[k] = diagonal ? kDiagonalCost : kStraightCost;
    }
  }
};

// The rule over one blocked grid (a map's own, or a planner's copy with stamps).
struct MoveRule {
  const Moves& moves;
  const std::uint8_t* blocked;  // padded, 1 = blocked
  const std::uint8_t* headings; // padded, GroundMap::headings; null for a round footprint

  MoveRule(const Moves& m, const std::uint8_t* b, const GroundMap& map)
    : moves(m), blocked(b), headings(map.headings.empty() ? nullptr : map.headings.data()) {}

  // The move from `from` along k.
  bool forward(std::size_t from, int k) const {
    const std::size_t to = from + moves.offset[k];
    if (blocked[to]) return false;
    if (k >= 4 && (blocked[from + moves.side_a[k]] || blocked[from + moves.side_b[k]])) return false;
    return !headings || (headings[from] & headings[to] & (1u << k)) != 0;
  }
  // The move into `to` from its neighbour along k (which moves along the opposite of k).
  bool backward(std::size_t to, int k) const {
    const std::size_t from = to + moves.offset[k];
    if (blocked[from]) return false;
    if (k >= 4 && (blocked[to + moves.side_a[k]] || blocked[to + moves.side_b[k]])) return false;
    return !headings || (headings[from] & headings[to] & (1u << kOppositeMove[k])) != 0;
  }
  // The factor on every step into `to`, and what the move along k (or its opposite) into it costs.
  std::uint32_t factor_into(std::size_t to) const { return headings && headings[to] != kAllHeadings ? kBandPenalty : 1; }
  std::uint32_t cost_into(std::size_t to, int k) const { return moves.cost[k] * factor_into(to); }
};

} // namespace hemuro::physics::detail
