#pragma once
// Continuing a run whose process ended before the run did (killed, powered off, interrupted):
// `hemuro run --resume OUT`. What survives is on the disk, written through as it happened: the actors'
// journals (journal/*.journal) and the run's history (journal/history.jsonl, from the recorder). The
// resumed run starts its clock where the history stops (1 ms later), under the same seed and
// options; the owners replay their journals (missions in flight are asked of their executors or offered
// again) and the robots theirs. Virtual time has no world to ask where the robots were: each robot is
// re-created at its last recorded sample (position, heading, battery; without samples, where the
// scenario starts it); a ros world is the robots' own. To the history (and so to the invariant checker)
// the resume is every robot, station and owner going down when the process ended and coming back when
// the run goes on, with a run_resumed event between that says how long the run stood still.

#include "history/event.hpp"
#include "runtime/prepared_run.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace hemuro::runtime {

struct RobotPlace {
  planning::Position position;
  double yaw = 0.0;
  double battery = -1.0;          // [%]; -1: not recorded
};

struct ResumePoint {
  history::History history;       // the run's history so far, without the earlier process's end of run
  double stopped_at = 0.0;        // [s] simulated: its last event
  double resume_at = 0.0;         // [s] simulated: where the clock starts again
  double gap_wall_s = 0.0;        // wall seconds between the last event written and the resume
  std::string how;                // interrupted (it ended its run) | died (it never did)
  std::map<std::string, RobotPlace> robots;  // each robot's last sample
};

// Reads `out_dir`'s history; throws std::runtime_error naming the file and what is wrong (no history
// to resume from, or a run that has ended: "all_missions_done").
ResumePoint read_resume_point(const std::filesystem::path& out_dir);

// The run with its robots where they were (for the worlds made here; a ros world is left alone).
PreparedRun resumed_run(const PreparedRun& run, const ResumePoint& at);

// The resume's events: every robot, station and owner down at stopped_at, run_resumed, and each back
// up at resume_at (actor_restarted, detail "resumed").
history::History resume_events(const PreparedRun& run, const ResumePoint& at);

inline constexpr std::string_view resumed_detail = "resumed";

} // namespace hemuro::runtime
