#pragma once
// What history.jsonl keeps of a run's history, so that it stays bounded per
// mission at any size, without a trace level chosen by hand. The run itself,
// its invariant checker, summary and report read the whole history; only the
// file is thinned, by this rule (docs/design.md, "Outputs at scale"):
//
//   robot samples   a robot's samples between two of its other events (a run of
//                   samples while it moves or charges) keep the first and the last;
//                   between them, a sample is kept only where the robot, drawn
//                   straight and at even speed from one kept sample to the next, would
//                   be more than `sample_error_m` from where it was at that time, or
//                   its battery, drawn likewise, more than `sample_error_pct` off
//                   (Douglas-Peucker on both); a battery outside [0, 100] % is always kept
//   robot paths     a robot_path event that the robot's next one replaces within
//                   `path_superseded_s` is left out (a burst of replans keeps its last)
//   auction rounds  a mission's offers, awards, bounded waits (step_opened and
//                   step_closed) and explanations (mission_unallocated) are kept for its
//                   first `rounds_kept` auctions and for the `rounds_kept` auctions up to
//                   each of its milestones (a start, an execution, a reallocation, its
//                   end, its last auction); rounds in between (re-offers nobody took,
//                   awards declined) are left out: missions.csv counts every one; and
//                   in a round kept, of its awards one robot after another (an award,
//                   and the bounded wait step_opened/closed named <id>#<auction>/award/<n>),
//                   the first `awards_kept` and the last are kept
//
// Every other event is kept, in order. Thinning a thinned history changes nothing.

#include "history/event.hpp"

#include <cstddef>
#include <cstdint>

namespace hemuro::history {

struct ThinningRule {
  double sample_error_m = 0.25;       // [m]
  double sample_error_pct = 0.5;      // [% of battery]
  double path_superseded_s = 1.0;     // [s]
  std::uint32_t rounds_kept = 3;      // [auctions]
  std::uint32_t awards_kept = 2;      // [awards in a round]
};

struct ThinningCounts {
  std::size_t samples_dropped = 0;
  std::size_t paths_dropped = 0;
  std::size_t round_events_dropped = 0;
};

History thin(const History& history, const ThinningRule& rule = {}, ThinningCounts* counts = nullptr);

} // namespace hemuro::history
