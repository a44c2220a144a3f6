#pragma once
// The `hemuro` subcommands. Each returns the process exit code:
// 0 success; 1 bad input or an error (a message on stderr names the file and
// what is wrong); 2 the run ended with missions lost or unfinished; 3 an
// invariant was broken (ranked above 2); 130 interrupted (cli/interrupt.hpp).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::cli {

// Faults to inject, from the command line (added to the scenario's own).
struct FaultArgs {
  std::vector<std::string> faults;   // 'crash Thor at 120', ... (config/fault_schedule.hpp)
  double drop = 0.0;
  double delay = 0.0;
  double duplicate = 0.0;
  double reorder = 0.0;
};

// The dashboard (web/): where it listens, its token, how long it stays after the run.
struct WebArgs {
  std::string listen;         // "[HOST:]PORT"; "" = no dashboard
  std::string token;          // "" = a fresh one where the host is not loopback, none otherwise
  double linger = -1.0;       // [s] serving after the run has ended; < 0 = until interrupted (Ctrl-C)
  bool paused = false;        // the run's clock held at 0 until the page resumes it (virtual time)
  double intake_rate = 2.0;   // [missions/s] a client may add on average (5 s worth at once): 429 beyond
  std::size_t intake_open = 100;  // missions added from outside that may be open at once: 429 beyond
};

// --set name=value, repeated.
using Settings = std::vector<std::string>;

struct RunArgs {
  std::string scenario;
  Settings settings;
  std::optional<std::uint64_t> seed;
  std::string out;            // "" = out/<scenario name>
  double realtime = 0.0;      // 0 = virtual time
  bool quiet = false;
  std::string log_level = "info"; // of the event lines: debug (also every bid), info, off
  bool strict = false;        // the scenario's warnings are errors
  bool no_sync = false;       // journals reach the OS at each record, but nobody waits for the disk
  FaultArgs faults;
  double expires_after = 0.0; // [s] absolute deadline of missions the scenario leaves without one; 0 = none
  double pace = 0.0;          // virtual time: simulated seconds per wall second; 0 = as fast as possible
  WebArgs web;
  unsigned nodes = 1;         // > 1: that many local node processes (cluster/launcher.hpp)
  std::vector<std::string> node_faults;  // with nodes: 'kill node1 at 8', 'stop node2 at 5 for 10', 'cut node1 at 9 for 20'
  std::string tls;            // with nodes: a folder of ca.pem, cert.pem, key.pem (cluster/tls.hpp); "" = plain TCP
  bool owners_node = false;   // with nodes: the mission owners on a node of their own ("owners"), not the world node
  bool stations_node = false; // with nodes: the charging stations on a node of their own ("stations")
  std::string resume;         // "" or OUT: continue the run there whose process ended (OUT/run.json says how)
  bool force = false;         // replace a run that --out already holds
  std::vector<std::string> given;  // the options given, by name (--resume takes only a few)
};

// A batch split over machines (docs/design.md, "Batches on many machines"; README, "Running a sweep on a cluster").
struct ShardArgs {
  std::string shard;           // "I/N": only the runs of shard I of N ("" = every run)
  bool resume = false;         // keep the runs whose folder holds a complete result of the same run
};

// `hemuro batch --slurm`: the sweep as a Slurm job array of `shards` tasks.
struct SlurmArgs {
  bool submit = false;
  std::string partition;       // "" = the cluster's default
  std::size_t shards = 4;      // array tasks
  std::string time;            // a task's time limit, as sbatch --time takes it ("" = the partition's)
  bool wait = false;           // wait for the array, submit failed tasks once more, then merge
};

struct BatchArgs {
  std::vector<std::string> scenarios;
  std::string sweep_file;      // "" = none
  std::vector<std::string> sweeps;  // name=v1,v2
  std::string seeds;           // "" = each scenario's seed
  unsigned jobs = 0;           // 0 = the number of cores
  std::string out;             // "" = out/batch
  bool quiet = false;
  ShardArgs shards;
  SlurmArgs slurm;
  std::vector<std::string> merge;   // --merge OUT [DIR...]: the shards in the DIRs (default OUT) as one batch in OUT
};

int run_command(const RunArgs& args);

// `hemuro node`: a part of a distributed run (cluster/): the world node (--listen) or a robots node (--join).
struct NodeArgs {
  std::string scenario;
  Settings settings;
  std::string listen;         // world node: [HOST:]PORT
  std::string join;           // robots node: HOST:PORT of the world node
  std::string role;           // "" (from --listen / --join), world, robots
  std::string robots;         // A,B: the robots it hosts
  std::string owners;         // A,B: the mission owners it hosts (world node: "none"; not given: every one)
  bool owners_given = false;
  std::string stations;       // A,B: the charging stations it hosts (as owners)
  bool stations_given = false;
  std::string name;           // robots node: its name in the run ("" = <host>-<pid>)
  double join_timeout = 30.0; // [s] world: for every robot to have a node; robots: to reach the world node
  std::string port_file;      // world: where its port is written once it listens
  bool relayed = false;       // world: its robots nodes join through the launcher's relay, which makes the cuts
  // The world node's own, as for `hemuro run`:
  RunArgs run;
  std::vector<std::string> world_only;  // the world-only options that were given (errors on a robots node)
};
int node_command(const NodeArgs& args);

struct CompareArgs {
  std::string scenario;
  std::string allocators = "contract_net,joint";  // a,b,c
  std::string seeds;           // "" = the scenario's seed
  Settings settings;           // --set name=value
  unsigned jobs = 0;
  std::string out;             // "" = out/compare
  double milp_time_limit = 20.0;  // [s]
  ShardArgs shards;
};
// A table per allocator beside the exact baseline (runtime/compare.hpp).
int compare_command(const CompareArgs& args);

struct ChaosArgs {
  std::string scenario;
  std::size_t runs = 100;
  unsigned jobs = 0;          // 0 = the number of cores
  std::uint64_t seed = 1;
  int max_faults = 4;
  std::string out;            // where failing runs are kept; "" = out/chaos-<scenario name>
  double expires_after = 0.0; // [s] absolute deadline of missions without one; 0 = 3 x the undisturbed makespan + 300 s
  Settings settings;          // --set name=value
  unsigned nodes = 0;         // > 1: distributed runs on that many local node processes, under node faults
  double realtime = 10.0;     // with nodes: the runs' factor
  bool owners_node = false;   // with nodes: the mission owners on a node of their own, faulted too
  double max_failed_share = 0.1;  // more of the campaign's missions failed than this share: a violation
};

// 0 when no run broke an invariant; 3 when one did (the command to replay it is printed) or more missions
// failed than --max-failed-share; 2 when none did but missions were left open or lost; 130 interrupted.
int chaos_command(const ChaosArgs& args);

// Replays a finished run (its history.jsonl and scene.json) in the dashboard, until interrupted.
int serve_command(const std::string& out_dir, const WebArgs& web);
int batch_command(const BatchArgs& args);
// Loads the scenario as a run would and checks its work (runtime/work_check.hpp): 1 with every problem on
// stderr. --strict: a scenario's warnings (a parameter that nothing uses, robots its base cuts) are errors.
// `plan`: also writes the drawing of where the robots can go there (report/plan_page.hpp).
int check_scenario_command(const std::string& scenario, const Settings& settings, bool strict = false,
                           const std::string& plan = "");
// `hemuro check-model`: a URDF or a xacro, loaded as a simulation loads it.
struct ModelCheckArgs {
  std::string urdf;
  std::vector<std::string> package_paths;  // --package-path, searched before the URDF's folders and ROS_PACKAGE_PATH
  std::vector<std::string> xacro_args;     // --arg NAME:=VALUE
  bool expand = false;                     // --expand: print the expanded URDF instead
};
int check_model_command(const ModelCheckArgs& args);
int check_world_command(const std::string& world, const std::vector<std::string>& model_paths,
                        const std::string& waypoints, bool compile = false);

} // namespace hemuro::cli
