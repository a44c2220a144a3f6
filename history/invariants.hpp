#pragma once
// The invariants every run must keep, checked over its history. The checker
// is the protocols' specification in executable form; chaos campaigns run it
// over thousands of fault schedules, and tests run it over deliberately
// broken runs so that it is known to be able to fail.
//
//   mission_ends_once        every booked mission ends exactly once (completed, failed, cancelled), or
//                            is reported open by its owner when the run stops, with the reason
//   single_executor          no mission is executed by two robots at once, and no award is executed
//                            twice
//   completed_by_live_robot  a completed mission was completed by a robot that ran it to the end
//                            without going down
//   spots_released           at the end, no charging spot is held for a robot that is down, occupied
//                            by a robot that left it, or reserved past its expiry (a reservation whose
//                            answer was lost is bounded by its expiry: it is not leaked)
//   steps_bounded            every bounded protocol step (offer, award, execution, charging auction,
//                            spot reservation) ended within its bound (an owner's, plus the time its
//                            node was frozen meanwhile: fault_injected frozen-with-node), or the run
//                            stopped first
//   battery_in_range         battery levels stay within [0, 100] %
//   charged_in_reach         no robot's battery reaches 0 % while a charging spot was in reach: a depletion
//                            since its last charge is excused only by an out_of_reach (nothing it could
//                            fly or drive to was in reach) or by a drain or stall injected into it
//   grounded_at_end          no UAV is airborne when a run whose missions all ended stops (robot_final)
//   outcomes_heard           a mission its executor gave up (ended it unfinished, or let its reservation
//                            lapse) while its owner had it running is not shown as running past one protocol
//                            timeout (Bounds::outcome_bound): the give-up reached the owner
//   failures_explained       every failed mission names a reason of the documented list
//                            (planning/mission.hpp: absolute_deadline, retry_limit, no_capable_robot,
//                            unallocated), every reallocation a FailureReason
//   terminated               the run ended because every mission had ended

#include "history/event.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hemuro::history {

// The bounds of the protocol steps [s], from the scenario.
struct Bounds {
  double bid_window = 5.0;
  double award_window = 2.0;
  double watchdog_grace = 10.0;
  double charge_bid_window = 5.0;
  double charge_award_window = 2.0;
  double slack = 5.0;             // message latencies, link delays, restart delays
  double report_period = 3.0;     // a robot repeats an unacknowledged outcome this often
  // How long an outcome may take to reach its owner: the robot repeats it five times meanwhile.
  double outcome_bound() const { return 2.0 * award_window + 5.0 * report_period + slack; }
};

struct Violation {
  std::string invariant;
  double time = 0.0;              // [s] when it was seen
  std::string detail;
};

struct Verdict {
  std::vector<Violation> violations;
  std::size_t missions = 0;       // booked missions checked
  std::size_t events = 0;
  bool ok() const { return violations.empty(); }
};

Verdict check(const History& history, const Bounds& bounds);

std::vector<std::string_view> invariant_names();

} // namespace hemuro::history
