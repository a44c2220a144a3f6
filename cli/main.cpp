// hemuro: the command-line entry point.

#include "cli/arguments.hpp"
#include "cli/batch_options.hpp"
#include "cli/commands.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace {

constexpr const char* exit_codes_help =
  "Exit codes:\n"
  "  0  success (run: every mission reached an end, completed or given up)\n"
  "  1  an error: a usage error, or bad input (the message names the file, the entry and what is wrong)\n"
  "  2  run, batch: some missions were still open or lost when a run stopped\n"
  "  3  run: an invariant of the run was broken (ranked above 2; `terminated` alone is 2's); chaos: some\n"
  "     schedule broke one, or too many missions failed (--max-failed-share)\n"
  "  4  run --nodes, node: the world node was lost (a robots node lost it, or it was killed)\n"
  "  130  interrupted (Ctrl-C, SIGTERM): what ran was ended and its outputs written; a second Ctrl-C quits at once";

// A message as the terminal may show it: control characters other than line breaks and tabs as \xNN.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\t') || u == 0x7F) {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02X", u);
      out += code;
    } else {
      out += c;
    }
  }
  return out;
}

} // namespace

int main(int argc, char** argv) {
  using namespace hemuro::cli;
  spdlog::set_pattern("%^[%l]%$ %v");
  spdlog::set_level(spdlog::level::warn);

  CLI::App app{"hemuro: heterogeneous multi-robot missions, decomposed, auctioned and run in simulated time"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "hemuro 0.1.0");
  app.footer(exit_codes_help);

  RunArgs run;
  std::string seed, realtime;
  auto* run_cmd = app.add_subcommand("run", "Run a scenario and write events.log, missions.csv and summary.json");
  run_cmd->footer(exit_codes_help);
  run_cmd->add_option("SCENARIO", run.scenario, "Scenario file (YAML)");
  run_cmd->add_option("--resume", run.resume,
                      "Continue the run in OUT whose process ended (killed, powered off, interrupted) from its "
                      "journals, as it was started (OUT/run.json); takes no SCENARIO and no option that changes the run");
  run_cmd->add_flag("--force", run.force, "Replace the run that --out already holds (its journals and outputs)");
  auto* seed_opt = run_cmd->add_option("--seed", seed, "Random seed, 0 to 2^64-1 (default: the scenario's)");
  run_cmd->add_option("--out", run.out, "Output folder (default: out/<scenario name>)");
  auto* realtime_opt =
    run_cmd
      ->add_option("--realtime", realtime,
                   "Run against the wall clock, F simulated seconds per second (default 1; at most 100 with "
                   "physics at 20 Hz)")
      ->expected(0, 1);
  run_cmd->add_option("--set", run.settings, "Set a scenario parameter: name=value (repeatable)");
  run_cmd->add_flag("--quiet", run.quiet, "Print only the summary: no event lines, no progress bar");
  run_cmd->add_flag("--no-sync", run.no_sync,
                    "Do not wait for the disk at the journals' sync points (fdatasync, 3 per mission): a killed run "
                    "still finds its journals, a power loss may lose their last records");
  run_cmd->add_flag("--strict", run.strict,
                    "Refuse the scenario's warnings: a parameter that no entry uses, robots or missions its base file cuts");
  run_cmd->add_option("--log-level", run.log_level,
                      "Event lines in events.log and on the terminal: debug (also every bid), info (default), off")
    ->check(CLI::IsMember({"debug", "info", "off"}));
  run_cmd->add_option("--fault", run.faults.faults,
                      "Inject a fault (repeatable): 'crash|kill TARGET at T', 'crash-owner|kill-owner AGENT at T', "
                      "'mute ROBOT at T [for D]', 'stall ROBOT at T for D', 'drain ROBOT at T by P'");
  run_cmd->add_option("--drop", run.faults.drop, "Probability that a message between agents is lost")
    ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--delay", run.faults.delay, "Delay every message between agents by up to this many seconds")
    ->check(CLI::Range(0.0, 60.0));
  run_cmd->add_option("--duplicate", run.faults.duplicate, "Probability that a message between agents arrives twice")
    ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--reorder", run.faults.reorder,
                      "Probability that a message between agents is held back behind later ones")
    ->check(CLI::Range(0.0, 1.0));
  run_cmd->add_option("--expires-after", run.expires_after,
                      "Absolute deadline [s], from its offer, of every mission the scenario leaves without one")
    ->check(CLI::Range(1.0, 1e9));
  run_cmd->add_option("--pace", run.pace, "Virtual time at a watchable pace: F simulated seconds per wall second")
    ->check(CLI::Range(0.001, 1e6));
  auto add_web = [](CLI::App* cmd, WebArgs& web) {
    cmd->add_option("--web", web.listen,
                    "Serve the dashboard on [HOST:]PORT (host 127.0.0.1 when not given; port 0: any free port); "
                    "a host not loopback needs a token, printed at start");
    cmd->add_option("--web-token", web.token, "The dashboard's token (default: a fresh one where the host is not loopback)");
    cmd->add_option("--web-linger", web.linger,
                    "Seconds the dashboard stays after the run (default: until Ctrl-C)");
  };
  add_web(run_cmd, run.web);
  run_cmd->add_flag("--paused", run.web.paused, "With --web: hold the clock at 0 until the page resumes it");
  run_cmd->add_option("--web-intake-rate", run.web.intake_rate,
                      "With --web: missions per second one client may add (5 s worth at once; 429 beyond)")
    ->check(CLI::Range(0.01, 1000.0));
  run_cmd->add_option("--web-intake-open", run.web.intake_open,
                      "With --web: missions added from outside that may be open at once (429 beyond)")
    ->check(CLI::Range(1, 100000));
  run_cmd->add_option("--nodes", run.nodes,
                      "Run on N local node processes: the world node and N-1 robots nodes, over CAF's networking on "
                      "loopback (needs --realtime)")
    ->check(CLI::Range(1, 64));
  run_cmd->add_option("--tls", run.tls,
                      "With --nodes: mutual TLS between the nodes, with DIR/ca.pem, DIR/cert.pem, DIR/key.pem");
  run_cmd->add_flag("--owners-node", run.owners_node,
                    "With --nodes: the mission owners on a node of their own (named owners), which the world node "
                    "stands by for: when it is lost, the owners start on the world node from their journals");
  run_cmd->add_flag("--stations-node", run.stations_node,
                    "With --nodes: the charging stations on a node of their own (named stations), which the world "
                    "node stands by for: when it is lost, the stations start afresh on the world node");
  run_cmd->add_option("--node-fault", run.node_faults,
                      "With --nodes: 'kill NODE at T' (SIGKILL), 'stop NODE at T [for D]' (SIGSTOP) of a node other "
                      "than the world node (node1 to nodeK, or owners), or 'cut NODE at T [for D]' (a network "
                      "partition from the world node; when it heals, the node's robots rejoin on NODEb) of a robots "
                      "node (repeatable)");

  NodeArgs node;
  std::string node_seed, node_realtime;
  auto* node_cmd = app.add_subcommand("node", "Host a part of a distributed run: the world node (--listen) or a "
                                               "robots node (--join)");
  node_cmd->footer(exit_codes_help);
  node_cmd->add_option("SCENARIO", node.scenario, "Scenario file (YAML), the same on every node")->required();
  node_cmd->add_option("--set", node.settings, "Set a scenario parameter: name=value (repeatable; the same on every node)");
  node_cmd->add_option("--listen", node.listen, "The world node: listen on [HOST:]PORT (host 127.0.0.1 when not given; port 0: any free port)");
  node_cmd->add_option("--join", node.join, "A robots node: join the world node at HOST:PORT");
  node_cmd->add_option("--role", node.role, "world (with --listen) or robots (with --join)")
    ->check(CLI::IsMember({"world", "robots"}));
  node_cmd->add_option("--robots", node.robots, "The robots this node hosts: A,B (a robots node needs some; the world "
                                                "node hosts none unless given)");
  auto* owners_option = node_cmd->add_option(
    "--owners", node.owners,
    "The mission owners (agents owning missions) this node hosts: A,B. The world node hosts every owner unless "
    "given (none: no owner); it stands by for the others and starts them from their journals when their node is lost");
  auto* stations_option = node_cmd->add_option(
    "--stations", node.stations,
    "The charging stations this node hosts: A,B. The world node hosts every station unless given (none: no "
    "station); it stands by for the others and starts them afresh when their node is lost");
  node_cmd->add_option("--name", node.name, "A robots node's name in the run (default: <host>-<pid>)");
  node_cmd->add_option("--join-timeout", node.join_timeout,
                       "Seconds the world node waits for every robot to have a node, and a robots node for the world "
                       "node to answer (default 30)")
    ->check(CLI::Range(0.1, 3600.0));
  node_cmd->add_flag("--quiet", node.run.quiet, "Print only the summary");
  node_cmd->add_option("--tls", node.run.tls,
                       "Mutual TLS: DIR/ca.pem (the authority), DIR/cert.pem and DIR/key.pem (this node's); every node "
                       "of the run needs it");
  struct WorldOnly {
    CLI::Option* option;
    std::string name;
  };
  std::vector<WorldOnly> world_only = {
    {node_cmd->add_option("--port-file", node.port_file, "The world node writes its port there once it listens"), "--port-file"},
    {node_cmd->add_option("--out", node.run.out, "The world node's output folder (default: out/<scenario name>)"), "--out"},
    {node_cmd->add_option("--seed", node_seed, "The run's seed (world node)"), "--seed"},
    {node_cmd->add_option("--realtime", node_realtime, "F simulated seconds per second (world node; default 1)")->expected(0, 1),
     "--realtime"},
    {node_cmd->add_option("--log-level", node.run.log_level, "Event lines: debug, info (default), off (world node)")
       ->check(CLI::IsMember({"debug", "info", "off"})), "--log-level"},
    {node_cmd->add_option("--fault", node.run.faults.faults, "Inject a fault into the world node's actors (repeatable)"), "--fault"},
    {node_cmd->add_option("--node-fault", node.run.node_faults,
                          "'kill NODE at T' or 'stop NODE at T [for D]' (world node; 'cut NODE at T [for D]' under "
                          "`hemuro run --nodes` only)"),
     "--node-fault"},
    // Given by `hemuro run --nodes` only: its relay makes the cuts, the world node traces them.
    {node_cmd->add_flag("--relayed", node.relayed)->group(""), "--relayed"},
    {node_cmd->add_option("--drop", node.run.faults.drop, "Link faults between the world node's agents")->check(CLI::Range(0.0, 1.0)), "--drop"},
    {node_cmd->add_option("--delay", node.run.faults.delay, "Link faults between the world node's agents")->check(CLI::Range(0.0, 60.0)), "--delay"},
    {node_cmd->add_option("--duplicate", node.run.faults.duplicate, "Link faults between the world node's agents")->check(CLI::Range(0.0, 1.0)), "--duplicate"},
    {node_cmd->add_option("--reorder", node.run.faults.reorder, "Link faults between the world node's agents")->check(CLI::Range(0.0, 1.0)), "--reorder"},
    {node_cmd->add_option("--expires-after", node.run.expires_after, "Absolute deadline [s] of missions without one (world node)")
       ->check(CLI::Range(1.0, 1e9)), "--expires-after"},
  };

  std::string serve_dir;
  WebArgs serve_web;
  serve_web.listen = "8080";
  auto* serve_cmd = app.add_subcommand("serve", "Replay a finished run in the dashboard (from its history.jsonl and scene.json)");
  serve_cmd->add_option("OUT_DIR", serve_dir, "The run's output folder")->required();
  add_web(serve_cmd, serve_web);

  ChaosArgs chaos;
  auto* chaos_cmd = app.add_subcommand("chaos", "Run a scenario under many random fault schedules and check every run");
  chaos_cmd->add_option("SCENARIO", chaos.scenario, "Scenario file (YAML)")->required();
  chaos_cmd->add_option("--set", chaos.settings, "Set a scenario parameter: name=value (repeatable)");
  chaos_cmd->add_option("--runs", chaos.runs, "Number of random fault schedules (default 100)")->check(CLI::Range(1, 10000000));
  chaos_cmd->add_option("--jobs", chaos.jobs, "Runs at once (default: the number of cores)")->check(CLI::Range(0, 1024));
  std::string chaos_seed;
  auto* chaos_seed_opt = chaos_cmd->add_option("--seed", chaos_seed, "The campaign's seed, 0 to 2^64-1 (default 1)");
  chaos_cmd->add_option("--max-faults", chaos.max_faults, "At most this many faults per schedule (default 4)")
    ->check(CLI::Range(1, 100));
  chaos_cmd->add_option("--out", chaos.out, "Where failing runs are kept (default: out/chaos-<scenario name>)");
  chaos_cmd->add_option("--expires-after", chaos.expires_after,
                        "Absolute deadline [s] of missions the scenario leaves without one "
                        "(default: 3 x the undisturbed makespan + 300)")
    ->check(CLI::Range(1.0, 1e9));

  chaos_cmd->add_option("--nodes", chaos.nodes,
                        "Distributed runs on N local node processes, under random kills, stops and network cuts of "
                        "robots nodes, in real time (--jobs runs at once)")
    ->check(CLI::Range(3, 64));
  chaos_cmd->add_flag("--owners-node", chaos.owners_node,
                      "With --nodes: the mission owners on a node of their own (one of the N), killed or stopped in "
                      "half of the schedules besides");
  chaos_cmd->add_option("--realtime", chaos.realtime, "With --nodes: the runs' factor (default 10)")
    ->check(CLI::Range(0.01, 100.0));
  chaos_cmd->add_option("--max-failed-share", chaos.max_failed_share,
                        "The share of the campaign's missions that may fail (given up: deadline, retry limit, ...) "
                        "before that counts as a violation (default 0.1)")
    ->check(CLI::Range(0.0, 1.0));

  BatchArgs batch;
  auto* batch_cmd = app.add_subcommand("batch", "Run scenarios over a sweep of parameters and seeds, in parallel; "
                                                 "write table.csv, report.html and a folder per run");
  batch_cmd->add_option("SCENARIO", batch.scenarios, "Scenario files (YAML)");
  batch_cmd->add_option("--sweep-file", batch.sweep_file, "Sweep file (YAML): scenarios, their sweeps and seeds");
  batch_cmd->add_option("--sweep", batch.sweeps, "Sweep a parameter: name=v1,v2,... (repeatable)");
  batch_cmd->add_option("--seeds", batch.seeds, "Seeds: 1-5, 1,3,7 (default: each scenario's seed)");
  batch_cmd->add_option("--jobs", batch.jobs, "Runs at once (default: the number of cores)");
  batch_cmd->add_option("--out", batch.out, "Output folder (default: out/batch)");
  batch_cmd->add_flag("--quiet", batch.quiet, "Print only the summary, no progress bar");
  add_shard_options(*batch_cmd, batch.shards);
  add_cluster_options(*batch_cmd, batch);

  CompareArgs compare;
  auto* compare_cmd = app.add_subcommand("compare", "Run a scenario under several allocators and seeds and compare "
                                                     "them with the exact optimum or a proven lower bound");
  compare_cmd->add_option("SCENARIO", compare.scenario, "Scenario file (YAML)")->required();
  compare_cmd->add_option("--allocators", compare.allocators, "Allocators: a,b,c (default: contract_net,joint)");
  compare_cmd->add_option("--seeds", compare.seeds, "Seeds: 1-5, 1,3,7 (default: the scenario's seed)");
  compare_cmd->add_option("--set", compare.settings, "Set a scenario parameter: name=value (repeatable)");
  compare_cmd->add_option("--jobs", compare.jobs, "Runs at once (default: the number of cores)");
  compare_cmd->add_option("--out", compare.out, "Output folder for the runs (default: out/compare)");
  compare_cmd->add_option("--milp-time", compare.milp_time_limit, "Time limit of the exact baseline [s] (default 20)")
    ->check(CLI::Range(0.01, 3600.0));
  add_shard_options(*compare_cmd, compare.shards);

  std::string check_file;
  Settings check_settings;
  auto* check_cmd = app.add_subcommand("check", "Validate a scenario (models, URDFs, world, positions) without running it");
  check_cmd->add_option("SCENARIO", check_file, "Scenario file (YAML)")->required();
  check_cmd->add_option("--set", check_settings, "Set a scenario parameter: name=value (repeatable)");
  std::string check_plan;
  check_cmd->add_option("--plan", check_plan,
                        "Also draw where each robot model can go, with every named position, into FILE (HTML)");
  bool check_strict = false;
  check_cmd->add_flag("--strict", check_strict,
                      "The scenario's warnings are errors: a parameter that no entry uses, robots or missions its base file cuts");

  ModelCheckArgs model_check;
  auto* model_cmd = app.add_subcommand("check-model", "Load a URDF or a xacro as a simulation would and describe what was built");
  model_cmd->add_option("FILE", model_check.urdf, "URDF or xacro file")->required();
  model_cmd->add_option("--package-path", model_check.package_paths,
                        "Directory searched for package:// URIs and $(find) (repeatable; then the file's folder, its "
                        "parent and ROS_PACKAGE_PATH, searched for package.xml as rospack does)");
  model_cmd->add_option("--arg", model_check.xacro_args, "A xacro argument: NAME:=VALUE (repeatable), as urdf_args in a model file");
  model_cmd->add_flag("--expand", model_check.expand, "Print the expanded URDF (what xacro would write) instead");

  std::string world, waypoints;
  std::vector<std::string> model_paths;
  auto* world_cmd = app.add_subcommand("check-world", "Load an SDF world as a simulation would and describe it");
  world_cmd->add_option("FILE", world, "SDF or .world file")->required();
  world_cmd->add_option("--model-path", model_paths, "Directory searched for model:// URIs (repeatable)");
  world_cmd->add_option("--waypoints", waypoints, "Named positions file (default: <world>.waypoints.yaml beside it)");
  bool compile = false;
  world_cmd->add_flag("--compile", compile, "Also compile the world into the cache folder (docs/worlds.md, \"Compiled worlds\")");

  // The first word that is not an option names the subcommand (CLI11 would only say one is required).
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      std::fprintf(stderr, "hemuro: %s\nRun with --help for more information.\n",
                   printable(unknown_subcommand(word, names)).c_str());
      return 1;
    }
    break;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // --help and --version exit 0, every usage error 1
  }

  try {
    if (*run_cmd) {
      if (seed_opt->count() > 0) run.seed = parse_seed(seed);
      if (realtime_opt->count() > 0) run.realtime = parse_realtime(realtime);
      for (const auto* option : run_cmd->get_options())
        if (option->count() > 0 && option->get_name() != "--help")
          run.given.push_back(option->get_name().empty() ? "SCENARIO" : option->get_name());
      if (!run.scenario.empty()) run.given.push_back("SCENARIO");
      return run_command(run);
    }
    if (*node_cmd) {
      for (const auto& w : world_only)
        if (w.option->count() > 0) node.world_only.push_back(w.name);
      node.owners_given = owners_option->count() > 0;
      node.stations_given = stations_option->count() > 0;
      node.run.scenario = node.scenario;
      node.run.settings = node.settings;
      node.run.realtime = 1.0;
      if (!node_seed.empty()) node.run.seed = parse_seed(node_seed);
      if (std::find(node.world_only.begin(), node.world_only.end(), "--realtime") != node.world_only.end())
        node.run.realtime = parse_realtime(node_realtime);
      return node_command(node);
    }
    if (*serve_cmd) return serve_command(serve_dir, serve_web);
    if (*chaos_cmd) {
      if (chaos_seed_opt->count() > 0) chaos.seed = parse_seed(chaos_seed);
      return chaos_command(chaos);
    }
    if (*batch_cmd) return batch_command(batch);
    if (*compare_cmd) return compare_command(compare);
    if (*check_cmd) return check_scenario_command(check_file, check_settings, check_strict, check_plan);
    if (*model_cmd) return check_model_command(model_check);
    if (*world_cmd) return check_world_command(world, model_paths, waypoints, compile);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hemuro: %s\nRun with --help for more information.\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hemuro: error: %s\n", printable(e.what()).c_str());
    return 1;
  }
  return 1;
}
