#pragma once
// A run's history: what happened, in order, as the run's recorder saw it.
// Every actor reports the steps it takes (protocols/trace.hpp); the recorder
// is instrumentation, outside the fault model, like a test harness's log.
// The history is written to `history.jsonl` (one event per line, in order)
// and is what the invariant checker, the reports and replays read.
//
// One flat record for every kind: the fields each kind uses are listed
// beside it; the others keep their defaults.

#include "planning/position.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::history {

enum class Kind : std::uint8_t {
  // -- run --
  run_started,         // name = scenario, value = seed
  run_ended,           // reason = all_missions_done | max_time | stalled | ...
  // -- a mission, as its owner books it --
  mission_submitted,   // mission, owner, name = task, value = relative deadline [s],
                       // detail = the goals (history/mission_goals.hpp)
  mission_offered,     // mission, owner, auction, value = number of robots called
  mission_awarded,     // mission, owner, auction, robot, value = price
  mission_started,     // mission, owner, auction, robot, value = the robot's estimate [s]
  mission_reallocated, // mission, owner, auction, robot, reason (a FailureReason), detail
  mission_completed,   // mission, owner, auction, robot, value = execution time [s]
  mission_failed,      // mission, owner, reason (absolute_deadline | retry_limit | ...), detail
  mission_cancelled,   // mission, owner, detail
  mission_open,        // mission, owner, reason: still open when the run stopped, and why
  mission_unallocated, // mission, owner, auction, value = rounds in a row without a bid, detail = every
                       // robot's latest refusal (history/refusals.hpp): why the mission is waiting
  // -- a robot's own view of its work --
  execution_began,     // robot, mission, auction, owner
  execution_step,      // robot, mission, auction, name = atomic task, reason = travel | task | charge,
                       // detail = goal name
  execution_ended,     // robot, mission, auction, owner, ok, reason, detail, value = time taken [s]
  robot_status,        // robot, name = RobotStatus
  robot_sample,        // robot, position, yaw, battery [%]: at every status period while it moves
                       // and at every battery change
  // -- charging --
  charge_requested,    // robot, name = request, reason = low | cannot_finish | short_for_work, battery,
                       // value = the energy to the nearest spot as the robot estimated it [%]
  spot_reserved,       // robot, name = request, station = "Station/Spot", value = expiry [s]
  spot_occupied,       // robot, name = request, station = "Station/Spot", battery
  spot_released,       // robot, name = request, station = "Station/Spot", reason
  charge_ended,        // robot, name = request, ok = full, reason, battery
  // -- supervision and faults --
  actor_down,          // name = actor (e.g. "Thor", "Thor/executor", "CStation1/owner"), reason
  actor_restarted,     // name = actor, detail
  fault_injected,      // name = target, reason = fault kind, detail
  // -- the owner's bounded waits (bid windows, award windows): every one opened must be closed --
  step_opened,         // name = step id, owner, mission, auction, robot, reason = bids | award, value = bound [s]
  step_closed,         // name = step id, owner, mission, auction, robot, reason = outcome
  // -- motion, as the world planned it --
  robot_path,          // robot, detail = the path it follows now (history/robot_path.hpp), value = its length [m]
  // -- shared space --
  near_miss,           // robot, name = the other robot, reason = air | ground, value = their distance [m],
                       // position: the robot's; once per encounter, at its closest
  place_waited,        // robot, name = place (a goal, a door, a corridor segment, a spot's approach),
                       // value = how long it waited [s], detail = who held the place
  // -- a run continued by another process (hemuro run --resume) --
  run_resumed,         // name = how the earlier process ended (interrupted | died), value = wall seconds
                       // the run stood still, reason = the run's scenario; at the time the run goes on
  // -- a robot's battery and where it stands --
  out_of_reach,        // robot, battery, value = energy to the nearest charging spot or landing place [%],
                       // detail: no spot (or no landing place) was in reach; what it did instead
  robot_final,         // robot, position, battery (its last known), ok = airborne: where each robot is when
                       // the run stops
  reservation_lapsed,  // robot, mission, auction, owner: no start came for the award it confirmed; it told
                       // the owner (Failure no_start)
};

std::string_view to_string(Kind kind);
std::optional<Kind> parse_kind(std::string_view text);

struct Event {
  double time = 0.0;             // [s] simulated
  Kind kind = Kind::run_started;
  std::string mission;
  std::uint32_t auction = 0;
  std::string owner;
  std::string robot;
  std::string station;
  std::string name;
  std::string reason;
  std::string detail;
  bool ok = false;
  double value = 0.0;
  planning::Position position;   // [m] world frame
  double yaw = 0.0;              // [rad]
  double battery = -1.0;         // [%]; -1 when not given

  friend bool operator==(const Event&, const Event&) = default;
};

using History = std::vector<Event>;

} // namespace hemuro::history
