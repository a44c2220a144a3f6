#pragma once
// What a run's history keeps, so that it stays bounded per mission at any size
// (in memory and in history.jsonl), without a trace level chosen by hand: the
// recorder applies this rule as events arrive (Thinner), and history.jsonl is
// written through it once more (thin(), which also thins the robots' last runs
// of samples). The live feed sees every event. The rule (docs/design.md,
// "Outputs at scale"):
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
//                   the first `awards_kept` and the last are kept; a bounded wait that was
//                   never closed, or closed later than its own bound, is always kept (the
//                   invariant checker's steps_bounded sees every one that could break it)
//
// Every other event is kept, in order. Thinning a thinned history changes nothing.

#include "history/event.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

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

// The rule as events arrive: each taken event has the next sequence number (0, 1, ...); `take`
// appends those of the events taken so far that the rule now leaves out (an event may be named more
// than once). What it holds is bounded by the robots' open runs of samples and a few rounds per mission.
class Thinner {
public:
  explicit Thinner(ThinningRule rule = {});
  ~Thinner();
  Thinner(Thinner&&) noexcept;
  Thinner& operator=(Thinner&&) noexcept;

  void take(const Event& event, std::uint64_t seq, std::vector<std::uint64_t>& drop);
  // No more events: the robots' runs of samples still open are thinned too.
  void finish(std::vector<std::uint64_t>& drop);

private:
  struct State;
  std::unique_ptr<State> s_;
};

History thin(const History& history, const ThinningRule& rule = {}, ThinningCounts* counts = nullptr);

} // namespace hemuro::history
