#pragma once
// The figures of one run, as written to summary.json.

#include "history/invariants.hpp"

#include <cstdint>
#include "planning/refusal.hpp"

#include <map>
#include <string>
#include <vector>

namespace hemuro::actors {
struct MessageCounters;
struct FrontCounters;
}
namespace hemuro::physics {
class World;
}

namespace hemuro::runtime {

struct PreparedRun;

struct RobotFigures {
  std::size_t missions_completed = 0;
  double distance_m = 0.0;        // driven or flown
  double airborne_s = 0.0;
  double battery_end = -1.0;      // [%] as the world holds it at the end; -1 when unknown
  std::string status_end;         // last status the directory heard of ("down" when it is not up)
};

// Where a resumed run stood still (hemuro run --resume).
struct RunGap {
  double at_s = 0.0;              // simulated: where the run went on
  double wall_s = 0.0;            // how long it stood still
  std::string how;                // how the earlier process ended: interrupted | died
};

// A mission still open when the run stopped, as its owner reported it.
struct OpenMission {
  std::string mission, owner, robot, reason;
};

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string allocator;
  std::string backend;
  double realtime_requested = 0.0;  // 0: virtual time
  std::string end_reason;           // all_missions_done | max_time | stalled | supervision_gave_up | interrupted
  std::string end_detail;           // supervision_gave_up: why (a permanent fault's message)
  std::vector<RunGap> gaps;         // non-empty: a resumed run, and where it stood still

  std::size_t missions_declared = 0;
  std::size_t missions_offered = 0;
  std::size_t missions_completed = 0;
  std::size_t missions_failed = 0;
  std::map<std::string, std::uint64_t> missions_failed_by_reason;  // absolute_deadline, retry_limit, ...
  std::size_t missions_cancelled = 0;
  std::size_t missions_lost = 0;        // never ended and no owner held them when the run stopped
  std::size_t missions_unfinished = 0;  // still held, open, by a live owner when the run stopped
  std::vector<OpenMission> open_missions;
  std::uint64_t reallocations = 0;
  std::map<std::string, std::uint64_t> reallocations_by_reason;
  // Missions that failed for want of a robot, or were still waiting for one at the stop: every robot's
  // latest reason (history's mission_unallocated), by mission.
  std::map<std::string, std::vector<planning::RobotRefusal>> waiting_reasons;

  std::uint64_t charging_requests = 0;
  std::uint64_t charging_granted = 0;
  std::uint64_t charging_completed = 0;
  std::uint64_t charging_aborted = 0;
  std::uint64_t charging_no_offer = 0;

  double makespan_s = 0.0;        // simulated: when the last mission ended
  double sim_end_s = 0.0;         // simulated: when the run stopped
  double wall_s = 0.0;
  double realtime_factor = 0.0;   // sim_end_s / wall_s

  std::uint64_t messages = 0;     // between actors (an actor's own timers and traces are not counted)
  std::map<std::string, std::uint64_t> messages_by_receiver;
  std::uint64_t collisions_robot_world = 0;
  std::uint64_t collisions_robot_robot = 0;
  std::map<std::string, RobotFigures> robots;

  // Faults and recovery.
  std::map<std::string, std::uint64_t> faults_injected;   // by kind: crash, kill, mute, stall, drain
  std::map<std::string, std::uint64_t> link_faults;       // dropped, delayed, duplicated, reordered messages
  std::uint64_t restarts = 0;                             // actors restarted by their supervisors
  std::uint64_t service_messages_lost = 0;                // sent to a service while it was down
  history::Verdict verdict;                               // the invariant checker's
};

// The exit code a run's summary calls for: 130 interrupted; 3 an invariant broken, ranked above 2 (but
// `terminated` alone, which says only that missions were left open, is 2's); 2 missions lost or left
// unfinished; else 0.
int exit_code(const RunSummary& summary);

// The figures of a run, from its history and what its actors counted (the verdict is left to the caller).
RunSummary summarise(const PreparedRun& run, std::uint64_t seed, double realtime, const history::History& history,
                     const actors::MessageCounters& counters, const physics::World& world,
                     const actors::FrontCounters& directory_front, const actors::FrontCounters& logger_front);

} // namespace hemuro::runtime
