#pragma once
// Chaos campaigns: a scenario run under many random fault schedules, in
// parallel, each run checked by the invariant checker. A schedule is drawn
// from (campaign seed, run index) alone, so any run can be replayed.

#include "config/fault_schedule.hpp"
#include "runtime/run.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct ChaosOptions {
  std::size_t runs = 100;
  unsigned jobs = 0;                     // 0: the number of cores
  std::uint64_t seed = 1;                // the campaign's
  config::ChaosOptions schedules;        // how faults are drawn
  std::filesystem::path keep_dir;        // where failing runs are kept; empty: nowhere
  double expires_after = 0.0;            // [s] absolute deadline for missions the scenario leaves without one:
                                         // a fault may leave a mission nobody can do, and it must still end
  std::function<void(std::size_t done, std::size_t total)> on_progress;  // from any thread
  double max_failed_share = 0.1;         // more of the campaign's missions failed than this: a violation
};

struct ChaosFailure {
  std::size_t run = 0;
  std::uint64_t seed = 0;                // the run's seed
  config::FaultSchedule schedule;
  std::vector<history::Violation> violations;
  std::filesystem::path kept;            // its outputs, when kept
  std::string replay;                    // the command line arguments that replay it
};

// What a campaign's missions came to, over all its runs.
struct CampaignMissions {
  std::size_t missions = 0;
  std::size_t completed = 0;
  std::size_t failed = 0;
  std::map<std::string, std::uint64_t> failed_by_reason;
  std::size_t cancelled = 0;
  std::size_t lost = 0;
  std::size_t unfinished = 0;
  void add(const RunSummary& s);
  void add(const CampaignMissions& other);
  double failed_share() const { return missions ? static_cast<double>(failed) / static_cast<double>(missions) : 0.0; }
};

struct ChaosReport {
  std::size_t runs = 0;                  // that ran to their end (an interrupt leaves the others out)
  bool interrupted = false;
  std::map<std::string, std::uint64_t> faults_by_kind;       // injected: crash, kill, mute, stall, drain; link_*
  std::map<std::string, std::uint64_t> violations_by_invariant;  // and failed_share, once, over the threshold
  std::size_t violations = 0;            // runs that broke an invariant, + 1 when failed_share is over the threshold
  CampaignMissions missions;
  double max_failed_share = 0.1;
  std::uint64_t restarts = 0;
  double wall_s = 0.0;
  std::vector<ChaosFailure> failures;    // by run index
};

// The failed share over `max_share` is one violation of the campaign (`failed_share`).
void check_failed_share(ChaosReport& report);

// The run's seed and schedule for run `index` of a campaign.
std::uint64_t chaos_run_seed(std::uint64_t campaign_seed, std::size_t index);
config::FaultSchedule chaos_schedule(const PreparedRun& run, std::uint64_t campaign_seed, std::size_t index,
                                     const config::ChaosOptions& options);

// The `hemuro run` arguments (after the scenario) that replay a run.
std::string replay_arguments(std::uint64_t seed, const config::FaultSchedule& schedule, double expires_after = 0.0);

ChaosReport run_chaos(const PreparedRun& run, const ChaosOptions& options);

// How long the scenario takes undisturbed [s]: where a campaign's faults should fall.
double undisturbed_makespan(const PreparedRun& run);

} // namespace hemuro::runtime
