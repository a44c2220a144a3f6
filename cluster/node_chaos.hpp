#pragma once
// `hemuro chaos SCENARIO --nodes N`: distributed runs under random node faults, each checked. Every
// schedule kills (SIGKILL), freezes (SIGSTOP) or cuts off (a network partition, cluster/relay.hpp)
// some robots nodes, for good or for a while, at random simulated times within the scenario's
// undisturbed makespan, never all of them (at least one robots node stays up, so that every mission
// can end); a cut node whose cut heals comes back as a new node (cluster/launcher.hpp). Missions get
// the campaign's absolute deadline (--expires-after), and a run still going past its wall limit is
// stopped and fails, so that every schedule ends. The runs go on
// local node processes in real time, `jobs` at once (they mostly wait on the clock); a schedule passes
// when the run exits 0 and its checker's verdict is clean. Failing runs are kept with the command that
// replays their schedule. The same seed draws the same schedules (not the same runs: real time
// replays nothing).

#include "cluster/launcher.hpp"
#include "runtime/chaos.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hemuro::cluster {

struct NodeChaosOptions {
  std::filesystem::path program;          // this binary
  std::string scenario;
  std::vector<std::string> settings;      // --set values
  std::vector<std::vector<std::string>> deal;  // the robots of each robots node (node1, node2, ...)
  std::size_t runs = 10;
  unsigned jobs = 1;                      // runs at once
  std::uint64_t seed = 1;
  double realtime = 10.0;
  double horizon = 60.0;                  // [s] simulated: faults fall within it
  std::vector<std::string> owners;        // non-empty: an owners node ("owners") hosts these, and is faulted too
  std::filesystem::path out;              // failing runs are kept here (run-NNN)
  double expires_after = 0.0;             // [s] > 0: the absolute deadline of missions the scenario leaves without
  double wall_limit = 0.0;                // [s] > 0: a run still going then is stopped, and fails
  double max_failed_share = 0.1;          // more of the campaign's missions failed: a violation
};

struct NodeChaosRun {
  std::size_t index = 0;
  std::vector<std::string> faults;        // as --node-fault takes them
  std::vector<CutReport> cuts;            // what became of the cut nodes
  int exit_code = 0;
  bool verdict_ok = false;
  std::vector<std::string> violations;    // "invariant at T s: detail", or why the run failed
  std::filesystem::path kept;             // "" when it passed (its folder removed)
  runtime::CampaignMissions missions;     // from its summary.json
  bool ok() const { return exit_code == 0 && verdict_ok; }
};

struct NodeChaosReport {
  std::size_t runs = 0;
  std::size_t violations = 0;             // schedules that failed
  std::map<std::string, std::size_t> faults_by_kind;  // kill, stop, stop-for, cut, cut-for
  std::size_t rejoins = 0;                // cut nodes whose robots came back on a new node
  std::vector<NodeChaosRun> failures;     // by index
  double wall_s = 0.0;
  runtime::CampaignMissions missions;
  double max_failed_share = 0.1;
  bool interrupted = false;               // the runs not started then are left out
};

// The node faults of schedule `run` (pure: the same seed and run draw the same).
// `robots_nodes`: how many robots nodes the run has (at least 2, or no fault is drawn). Stops and cuts
// for a while last 0.5 to 4 wall seconds (× `time_scale` in simulated seconds): shorter or longer
// than the 1.5 s in which a silent connection is closed. With `owners_node`, the owners node is killed,
// stopped, or stopped for a while in one schedule of two, besides (its owners fail over to the world
// node; it is not relayed, so it is not cut).
std::vector<std::string> draw_node_faults(std::uint64_t seed, std::size_t run, unsigned robots_nodes, double horizon,
                                          double time_scale, bool owners_node = false);

// `on_run` is called once per run as it ends (one call at a time, in the order they end).
NodeChaosReport run_node_chaos(const NodeChaosOptions& options, const std::function<void(const NodeChaosRun&)>& on_run);

} // namespace hemuro::cluster
