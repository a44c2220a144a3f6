#pragma once
// `hemuro chaos SCENARIO --nodes N`: distributed runs under random node faults, each checked. Every
// schedule kills (SIGKILL) or freezes (SIGSTOP, for good or for a while) some robots nodes at random
// simulated times within the scenario's undisturbed makespan, never all of them (at least one robots
// node stays up, so that every mission can end); the run goes on local node processes
// (cluster/launcher.hpp) in real time, one schedule after another; a schedule passes when the run
// exits 0 and its checker's verdict is clean. Failing runs are kept with the command that replays them.
// The same seed draws the same schedules (not the same runs: real time replays nothing).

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
  std::uint64_t seed = 1;
  double realtime = 10.0;
  double horizon = 60.0;                  // [s] simulated: faults fall within it
  std::filesystem::path out;              // failing runs are kept here (run-NNN)
};

struct NodeChaosRun {
  std::size_t index = 0;
  std::vector<std::string> faults;        // as --node-fault takes them
  int exit_code = 0;
  bool verdict_ok = false;
  std::vector<std::string> violations;    // "invariant at T s: detail", or why the run failed
  std::filesystem::path kept;             // "" when it passed (its folder removed)
  bool ok() const { return exit_code == 0 && verdict_ok; }
};

struct NodeChaosReport {
  std::size_t runs = 0;
  std::size_t violations = 0;             // schedules that failed
  std::map<std::string, std::size_t> faults_by_kind;  // kill, stop, stop-for
  std::vector<NodeChaosRun> failures;
  double wall_s = 0.0;
};

// The node faults of schedule `run` (pure: the same seed and run draw the same).
// `robots_nodes`: how many robots nodes the run has (at least 2, or no fault is drawn).
std::vector<std::string> draw_node_faults(std::uint64_t seed, std::size_t run, unsigned robots_nodes, double horizon);

NodeChaosReport run_node_chaos(const NodeChaosOptions& options, const std::function<void(const NodeChaosRun&)>& on_run);

} // namespace hemuro::cluster
