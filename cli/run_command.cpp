#include "cli/commands.hpp"

#include "cli/arguments.hpp"
#include "cli/dashboard_session.hpp"
#include "cli/interrupt.hpp"
#include "cli/settings.hpp"
#include "cli/terminal.hpp"
#include "cluster/launcher.hpp"
#include "cluster/node_faults.hpp"
#include "cluster/robots_node.hpp"
#include "cluster/world_node.hpp"
#include "config/scenario_faults.hpp"
#include "history/jsonl.hpp"
#include "report/run_report.hpp"
#include "ros/ros_run.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/run_actors.hpp"
#include "runtime/run_manifest.hpp"
#include "web/scene.hpp"

#include <unistd.h>

#include <vector>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace hemuro::cli {

namespace {

void print_summary(const runtime::RunResult& result, const config::Scenario& scenario, const std::filesystem::path& out,
                   bool per_robot) {
  const auto& s = result.summary;
  std::printf("\nScenario %s: seed %llu, allocator %s, %s backend, %s time\n", s.scenario.c_str(),
              static_cast<unsigned long long>(s.seed), s.allocator.c_str(), s.backend.c_str(),
              s.realtime_requested > 0 ? "real" : "virtual");
  if (!scenario.parameters.empty()) std::printf("  parameters      %s\n", parameter_line(scenario.parameters).c_str());
  std::printf("  missions        %zu offered, %zu completed, %zu failed, %zu lost, %zu unfinished (%s)\n",
              s.missions_offered, s.missions_completed, s.missions_failed, s.missions_lost, s.missions_unfinished,
              s.end_reason.c_str());
  if (!s.end_detail.empty()) std::printf("  ended by        %s\n", s.end_detail.c_str());
  for (const auto& g : s.gaps)
    std::printf("  resumed         at %.3f s, after its process %s (%.1f s standing still)\n", g.at_s,
                g.how == "interrupted" ? "was interrupted" : "died", g.wall_s);
  if (!s.missions_failed_by_reason.empty()) {
    std::printf("  failed          ");
    for (const auto& [reason, n] : s.missions_failed_by_reason) std::printf("%s %llu  ", reason.c_str(), static_cast<unsigned long long>(n));
    std::printf("\n");
  }
  for (const auto& [mission, reasons] : s.waiting_reasons) {
    std::printf("  %-15s no robot took it:", mission.c_str());
    for (const auto& r : reasons) std::printf(" %s (%s: %s);", r.robot.c_str(), std::string{planning::to_string(r.kind)}.c_str(), r.reason.c_str());
    std::printf("\n");
  }
  std::printf("  reallocations   %llu", static_cast<unsigned long long>(s.reallocations));
  for (const auto& [reason, n] : s.reallocations_by_reason)
    std::printf("  %s %llu", reason.c_str(), static_cast<unsigned long long>(n));
  std::printf("\n  charging        %llu requests, %llu completed\n", static_cast<unsigned long long>(s.charging_requests),
              static_cast<unsigned long long>(s.charging_completed));
  std::printf("  makespan        %.2f s simulated; wall %.3f s; %.0fx real time\n", s.makespan_s, s.wall_s,
              s.realtime_factor);
  if (!s.faults_injected.empty() || s.restarts > 0) {
    std::printf("  faults          ");
    for (const auto& [kind, n] : s.faults_injected) std::printf("%s %llu  ", kind.c_str(), static_cast<unsigned long long>(n));
    std::printf("restarts %llu\n", static_cast<unsigned long long>(s.restarts));
  }
  std::printf("  invariants      %s", s.verdict.ok() ? "all hold" : "VIOLATED");
  for (const auto& v : s.verdict.violations) std::printf("\n    %s at %.2f s: %s", v.invariant.c_str(), v.time, v.detail.c_str());
  std::printf("\n");
  std::printf("  messages        %llu   collisions %llu robot-world, %llu robot-robot\n",
              static_cast<unsigned long long>(s.messages), static_cast<unsigned long long>(s.collisions_robot_world),
              static_cast<unsigned long long>(s.collisions_robot_robot));
  if (per_robot) {
    std::printf("  %-12s %10s %12s\n", "robot", "completed", "distance_m");
    for (const auto& [name, r] : s.robots)
      std::printf("  %-12s %10zu %12.1f\n", name.c_str(), r.missions_completed, r.distance_m);
  }
  if (!out.empty())
    std::printf("Outputs in %s: events.log, missions.csv, summary.json, history.jsonl, report.html, scene.json\n",
                out.string().c_str());
}

// The default output folder, out/<name>: config checks that the name is one safe folder name.
std::filesystem::path default_out(const config::Scenario& s) {
  const std::filesystem::path name = s.name;
  if (name.empty() || name.has_parent_path() || name.is_absolute() || name == "." || name == "..")
    throw std::runtime_error(s.file + ": name: '" + s.name + "' is not a single folder name");
  return std::filesystem::path("out") / name;
}

} // namespace

config::FaultSchedule fault_schedule(const FaultArgs& args, const config::Scenario& scenario) {
  config::FaultSchedule s;
  const auto targets = config::fault_targets(scenario);
  for (const auto& text : args.faults) {
    auto parsed = config::parse_fault(text);
    if (auto* why = std::get_if<std::string>(&parsed)) throw std::invalid_argument("--fault: " + *why);
    const auto& f = std::get<config::FaultSpec>(parsed);
    if (auto why = config::check_target(f, targets)) throw std::invalid_argument("--fault '" + text + "': " + *why);
    s.faults.push_back(f);
  }
  s.link = {args.drop, args.delay, args.duplicate, args.reorder};
  return s;
}

namespace {

std::string fs_absolute(const std::string& path) { return std::filesystem::absolute(path).string(); }

void check_realtime(const RunArgs& args, const runtime::PreparedRun& run) {
  if (args.realtime > max_realtime(run.scenario.control_rate)) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "--realtime: at most %g for this scenario (physics.rate_hz %g): the world is stepped every "
                  "1 / (rate_hz x factor) wall seconds, and below 0.5 ms per step it falls behind the wall clock, "
                  "so motions time out and missions fail",
                  max_realtime(run.scenario.control_rate), run.scenario.control_rate);
    throw UsageError(text);
  }
}

runtime::RunOptions run_options(const RunArgs& args, const runtime::PreparedRun& run, const std::shared_ptr<Terminal>& terminal,
                                const std::filesystem::path& out) {
  runtime::RunOptions options;
  options.seed = args.seed;
  options.out_dir = out;
  options.realtime = args.realtime;
  options.terminal = make_terminal_logger(terminal);
  options.on_progress = [terminal](const runtime::Progress& p) { terminal->progress(p); };
  options.faults = fault_schedule(args.faults, run.scenario);
  options.expires_after = args.expires_after;
  options.log_level = args.log_level == "debug" ? actors::LogLevel::debug
                      : args.log_level == "off" ? actors::LogLevel::off
                                                : actors::LogLevel::info;
  options.drive.pace = args.pace;
  options.journal_sync = !args.no_sync;
  return options;
}

int exit_code_of(const runtime::RunResult& result) { return runtime::exit_code(result.summary); }

runtime::RunManifest manifest_of(const RunArgs& a) {
  runtime::RunManifest m;
  m.scenario = std::filesystem::absolute(a.scenario).lexically_normal().string();
  m.settings = a.settings;
  m.seed = a.seed;
  m.realtime = a.realtime;
  m.pace = a.pace;
  m.log_level = a.log_level;
  m.faults = a.faults.faults;
  m.drop = a.faults.drop;
  m.delay = a.faults.delay;
  m.duplicate = a.faults.duplicate;
  m.reorder = a.faults.reorder;
  m.expires_after = a.expires_after;
  return m;
}

// `run --resume OUT`: the run as OUT/run.json says it was started; only how it shows may change.
RunArgs resumed_args(const RunArgs& given) {
  for (const auto& option : given.given)
    if (option != "--resume" && option != "--quiet" && option != "--web" && option != "--web-token" &&
        option != "--web-linger")
      throw UsageError("--resume continues the run as it was started (" + given.resume + "/run.json): " +
                       (option == "SCENARIO" ? std::string{"give no SCENARIO"} : "it takes no " + option));
  const runtime::RunManifest m = runtime::read_run_manifest(given.resume);
  RunArgs a = given;
  a.scenario = m.scenario;
  a.settings = m.settings;
  a.seed = m.seed;
  a.realtime = m.realtime;
  a.pace = m.pace;
  a.log_level = m.log_level;
  a.faults = {m.faults, m.drop, m.delay, m.duplicate, m.reorder};
  a.expires_after = m.expires_after;
  a.out = given.resume;
  return a;
}

// A run never replaces another in silence.
void check_out_is_free(const std::filesystem::path& out, bool force) {
  const std::string held = runtime::run_held_in(out);
  if (held.empty()) return;
  if (!force)
    throw UsageError(out.string() + " holds a run already (" + held + "): give --force to replace it (its journals "
                     "and outputs), or --resume " + out.string() + " to continue it");
  std::fprintf(stderr, "hemuro: --force: replacing the run in %s (its journals and outputs)\n", out.string().c_str());
}

std::vector<std::string> split_names(const std::string& option, const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == ',') {
      if (item.empty()) throw UsageError(option + " '" + text + "': expected names separated by commas");
      out.push_back(item);
      item.clear();
    } else {
      item += text[i];
    }
  }
  return out;
}

void print_nodes(const std::vector<cluster::NodeReport>& nodes) {
  if (nodes.empty()) return;
  std::printf("  nodes          ");
  for (const auto& n : nodes) {
    std::string robots;
    for (const auto& r : n.robots) robots += (robots.empty() ? "" : ",") + r;
    std::printf(" %s (%s) %s", n.name.c_str(), robots.c_str(), n.state.c_str());
    if (n.state == "lost") {
      std::printf(" at %.2f s", n.lost_at);
      if (n.detection_s >= 0) std::printf(", %.3f s after its fault", n.detection_s);
    }
    std::printf(";");
  }
  std::printf("\n");
}

// What the launcher's relay cut, after the world node's summary.
void print_cuts(const std::vector<cluster::CutReport>& cuts) {
  for (const auto& c : cuts) {
    std::printf("  cut            '%s': ", c.cut.text.c_str());
    if (!c.made) {
      std::printf("not made (the run ended first)\n");
      continue;
    }
    if (c.node_ended_s >= 0) std::printf("%s ended %.3f s after it (exit %d)", c.cut.node.c_str(), c.node_ended_s, c.node_exit);
    else std::printf("%s did not end", c.cut.node.c_str());
    if (c.healed) std::printf("; healed");
    if (!c.rejoined.empty()) std::printf("; its robots rejoined on %s", c.rejoined.c_str());
    std::printf("\n");
  }
}

// `run --nodes N`: the world node and N - 1 robots nodes as local processes.
int run_distributed(const RunArgs& args, const runtime::PreparedRun& run, const std::filesystem::path& out) {
  if (args.realtime <= 0)
    throw UsageError("--nodes: distributed runs are in real time: add --realtime[=F] (a virtual clock across nodes "
                     "is not built yet)");
  if (!args.web.listen.empty()) throw UsageError("--nodes: the dashboard (--web) does not run on nodes yet");
  if (args.pace > 0) throw UsageError("--nodes: --pace is for virtual time; distributed runs are in real time");
  const std::size_t robots = run.scenario.robots.size();
  // The world node, and the owners and stations nodes when asked.
  const unsigned others = 1 + (args.owners_node ? 1 : 0) + (args.stations_node ? 1 : 0);
  if (args.nodes < others + 1)
    throw UsageError(std::string{args.owners_node ? "--owners-node" : "--stations-node"} + ": needs --nodes " +
                     std::to_string(others + 1) + " or more (the world node, " +
                     (args.owners_node && args.stations_node ? "the owners and stations nodes" : args.owners_node ? "the owners node" : "the stations node") +
                     " and a robots node)");
  if (args.nodes - others > robots)
    throw UsageError("--nodes " + std::to_string(args.nodes) + ": the scenario has " + std::to_string(robots) +
                     " robots, so at most " + std::to_string(robots + others) + " nodes (the world node" +
                     (args.owners_node ? ", the owners node" : "") + (args.stations_node ? ", the stations node" : "") +
                     " and one robots node per robot)");
  const unsigned robots_nodes = args.nodes - others;
  cluster::LocalRunPlan plan;
  for (const auto& f : args.node_faults) {
    const auto fault = cluster::parse_node_fault(f);
    const bool owners = (args.owners_node && fault.node == cluster::owners_node_name) ||
                        (args.stations_node && fault.node == cluster::stations_node_name);
    if (owners && fault.kind == cluster::NodeFault::Kind::cut)
      throw UsageError("--node-fault '" + f + "': a cut is made on a robots node's link (the " + fault.node +
                       " node is not relayed)");
    if (fault.kind == cluster::NodeFault::Kind::cut) plan.cuts.push_back(fault);
    bool known = owners;
    for (unsigned i = 0; i < robots_nodes; ++i) known = known || fault.node == cluster::robots_node_name(i);
    if (!known)
      throw UsageError("--node-fault '" + f + "': no node named '" + fault.node + "' (node1 to node" +
                       std::to_string(robots_nodes) + (args.owners_node ? ", or owners" : "") +
                       (args.stations_node ? ", or stations" : "") + ")");
  }
  plan.time_scale = args.realtime;
  plan.program = std::filesystem::read_symlink("/proc/self/exe");
  plan.scenario = args.scenario;
  for (const auto& s : args.settings) plan.common.insert(plan.common.end(), {"--set", s});
  if (!args.tls.empty()) {
    (void)cluster::tls_files(args.tls);  // checked once, before any node starts
    plan.common.insert(plan.common.end(), {"--tls", fs_absolute(args.tls)});
  }
  plan.world = {"--out", out.string(), "--realtime=" + std::to_string(args.realtime), "--log-level", args.log_level};
  if (args.seed) plan.world.insert(plan.world.end(), {"--seed", std::to_string(*args.seed)});
  if (args.quiet) plan.world.push_back("--quiet");
  for (const auto& f : args.faults.faults) plan.world.insert(plan.world.end(), {"--fault", f});
  const auto number = [](double x) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", x);
    return std::string{text};
  };
  if (args.faults.drop > 0) plan.world.insert(plan.world.end(), {"--drop", number(args.faults.drop)});
  if (args.faults.delay > 0) plan.world.insert(plan.world.end(), {"--delay", number(args.faults.delay)});
  if (args.faults.duplicate > 0) plan.world.insert(plan.world.end(), {"--duplicate", number(args.faults.duplicate)});
  if (args.faults.reorder > 0) plan.world.insert(plan.world.end(), {"--reorder", number(args.faults.reorder)});
  if (args.expires_after > 0) plan.world.insert(plan.world.end(), {"--expires-after", number(args.expires_after)});
  for (const auto& f : args.node_faults) plan.world.insert(plan.world.end(), {"--node-fault", f});
  if (args.owners_node) {
    plan.owners = runtime::owner_names(run.scenario);
    plan.world.insert(plan.world.end(), {"--owners", "none"});
  }
  if (args.stations_node) {
    for (const auto& st : run.scenario.stations) plan.stations.push_back(st.name);
    if (plan.stations.empty()) throw UsageError("--stations-node: the scenario has no charging station");
    plan.world.insert(plan.world.end(), {"--stations", "none"});
  }
  plan.robots.resize(robots_nodes);
  for (std::size_t i = 0; i < robots; ++i) plan.robots[i % plan.robots.size()].push_back(run.scenario.robots[i].name);
  check_out_is_free(out, args.force);
  std::filesystem::create_directories(out);
  plan.port_file = out / ".world-node-port";
  const cluster::LocalRunEnd end = cluster::run_local_nodes(plan);
  print_cuts(end.cuts);
  if (!end.message.empty()) std::fprintf(stderr, "hemuro: %s\n", end.message.c_str());
  return end.exit_code;
}

} // namespace

int run_command(const RunArgs& given) {
  stop_on_signals();
  if (!given.web.listen.empty()) (void)DashboardSession::options_of(given.web);  // before anything starts
  if (given.resume.empty() && given.scenario.empty()) throw UsageError("run: give a SCENARIO (or --resume OUT)");
  const RunArgs args = given.resume.empty() ? given : resumed_args(given);
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  report_scenario_warnings(run.scenario, args.strict);
  check_realtime(args, run);
  const std::filesystem::path out = args.out.empty() ? default_out(run.scenario) : std::filesystem::path(args.out);
  std::shared_ptr<const runtime::ResumePoint> resume;
  if (!given.resume.empty()) resume = std::make_shared<runtime::ResumePoint>(runtime::read_resume_point(out));
  if (args.nodes > 1) {
    // Bad faults stop the run before any node starts; the robots all run on robots nodes, which faults do not reach.
    for (const auto& f : fault_schedule(args.faults, run.scenario).faults)
      for (const auto& r : run.scenario.robots)
        if (f.target == r.name || f.target.rfind(r.name + "/", 0) == 0)
          throw UsageError("--fault '" + config::describe(f) + "': " + r.name +
                           " runs on a robots node, and faults reach only the world node's actors (--node-fault "
                           "kills or stops a whole node)");
    return run_distributed(args, run, out);
  }
  if (!args.node_faults.empty()) throw UsageError("--node-fault: needs --nodes N (N >= 2)");
  if (args.owners_node) throw UsageError("--owners-node: needs --nodes N (N >= 3)");
  if (args.stations_node) throw UsageError("--stations-node: needs --nodes N (N >= 3)");
  if (!args.tls.empty()) throw UsageError("--tls: needs --nodes N (N >= 2): a single process has no peers");
  (void)fault_schedule(args.faults, run.scenario);  // bad faults are usage errors, before anything else
  if (!resume) check_out_is_free(out, args.force);
  const bool bar = !args.quiet && isatty(STDOUT_FILENO) != 0;
  auto terminal = std::make_shared<Terminal>(stdout, bar, !args.quiet);
  terminal->progress({0.0, run.scenario.max_time, 0, run.scenario.missions.size()});
  runtime::RunOptions options = run_options(args, run, terminal, out);
  options.resume = resume;
  if (resume)
    std::printf("Resuming the run in %s at %.3f s (its process %s %.0f s ago)\n", out.string().c_str(),
                resume->resume_at, resume->how == "interrupted" ? "was interrupted" : "died", resume->gap_wall_s);
  else
    options.manifest = manifest_of(args);
  web::Scene scene = web::scene_of(run.scenario, *run.world);
  std::optional<DashboardSession> dashboard;
  if (!args.web.listen.empty()) dashboard.emplace(args.web, scene, options);
  const auto ros_interface = ros_bridge::use_ros_backend(run, options);
  const runtime::RunResult result = runtime::run_scenario(run, options);
  terminal->finish();
  report::write_run_report(out, {run.scenario, result, result.history, *run.world});
  web::write_scene(out / "scene.json", scene);
  print_summary(result, run.scenario, out, !args.quiet);
  if (dashboard && !runtime::interrupt_requested()) dashboard->linger(args.web.linger);
  return exit_code_of(result);
}

int node_command(const NodeArgs& args) {
  stop_on_signals();  // SIGTERM (a launcher that died) ends the node's part as at the run's end
  std::string role = args.role;
  if (!args.listen.empty() && !args.join.empty()) throw UsageError("node: give --listen (the world node) or --join (a robots node), not both");
  if (args.listen.empty() && args.join.empty()) throw UsageError("node: give --listen [HOST:]PORT (the world node) or --join HOST:PORT (a robots node)");
  const std::string implied = args.listen.empty() ? "robots" : "world";
  if (role.empty()) role = implied;
  if (role != implied)
    throw UsageError("--role " + role + ": a " + role + " node " + (role == "world" ? "listens (--listen)" : "joins (--join)"));
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  std::vector<std::string> robots = args.robots.empty() ? std::vector<std::string>{} : split_names("--robots", args.robots);

  if (role == "robots") {
    if (!args.world_only.empty())
      throw UsageError(args.world_only.front() + ": only the world node (--listen) takes it; a robots node gets the "
                       "run's seed, clock and outputs from the world node");
    cluster::RobotsNodeOptions node;
    node.join = cluster::parse_address("--join", args.join, false);
    node.robots = robots;
    if (args.owners_given) node.owners = split_names("--owners", args.owners);
    if (args.stations_given) node.stations = split_names("--stations", args.stations);
    node.connect_timeout = args.join_timeout;
    if (!args.run.tls.empty()) node.tls = cluster::tls_files(args.run.tls);
    if (args.name.empty()) {
      char host[256] = {};
      gethostname(host, sizeof host - 1);
      node.name = std::string{host}.substr(0, 40) + "-" + std::to_string(getpid());
    } else {
      node.name = args.name;
    }
    const cluster::RobotsNodeEnd end = cluster::run_robots_node(run, node);
    if (!end.message.empty()) std::fprintf(stderr, "hemuro: node %s: %s\n", node.name.c_str(), end.message.c_str());
    return end.exit_code;
  }

  if (!args.name.empty()) throw UsageError("--name: the world node is named 'world'; --name names a robots node");
  const RunArgs& ra = args.run;
  check_realtime(ra, run);
  cluster::WorldNodeOptions node;
  node.listen = cluster::parse_address("--listen", args.listen, true);
  node.robots = {robots.begin(), robots.end()};
  if (args.owners_given) {
    node.owners.emplace();
    if (args.owners != "none")
      for (const auto& o : split_names("--owners", args.owners)) node.owners->insert(o);
  }
  if (args.stations_given) {
    node.stations.emplace();
    if (args.stations != "none")
      for (const auto& st : split_names("--stations", args.stations)) node.stations->insert(st);
  }
  node.join_timeout = args.join_timeout;
  node.port_file = args.port_file;
  if (!ra.tls.empty()) node.tls = cluster::tls_files(ra.tls);
  for (const auto& f : ra.node_faults) {
    node.node_faults.push_back(cluster::parse_node_fault(f));
    if (node.node_faults.back().kind == cluster::NodeFault::Kind::cut && !args.relayed)
      throw UsageError("--node-fault '" + f + "': a cut is made by the relay of `hemuro run --nodes`, through which "
                       "its robots nodes join; a world node started by hand has none");
  }
  node.on_listening = [&](std::uint16_t port) {
    if (!ra.quiet) std::printf("World node listening on %s\n", cluster::to_string({node.listen.host, port}).c_str());
    std::fflush(stdout);
  };
  const std::filesystem::path out = ra.out.empty() ? default_out(run.scenario) : std::filesystem::path(ra.out);
  const bool bar = !ra.quiet && isatty(STDOUT_FILENO) != 0;
  auto terminal = std::make_shared<Terminal>(stdout, bar, !ra.quiet);
  runtime::RunOptions options = run_options(ra, run, terminal, out);
  options.manifest = manifest_of(ra);  // `hemuro run --resume OUT` continues it in one process
  web::Scene scene = web::scene_of(run.scenario, *run.world);
  const cluster::WorldNodeResult result = cluster::run_world_node(run, options, node);
  terminal->finish();
  report::write_run_report(out, {run.scenario, result.run, result.run.history, *run.world});
  web::write_scene(out / "scene.json", scene);
  print_summary(result.run, run.scenario, out, !ra.quiet);
  print_nodes(result.nodes);
  return exit_code_of(result.run);
}

int serve_command(const std::string& out_dir, const WebArgs& web) {
  (void)DashboardSession::options_of(web);  // before anything is read
  const std::filesystem::path dir(out_dir);
  if (!std::filesystem::is_directory(dir)) throw std::invalid_argument(out_dir + ": not a folder of a run's outputs");
  web::Scene scene = web::read_scene(dir / "scene.json");
  const history::History history = history::read_jsonl(dir / "history.jsonl");
  DashboardSession dashboard(web, std::move(scene), history);
  std::printf("Replaying %s: %zu events\n", out_dir.c_str(), history.size());
  dashboard.linger(web.linger);
  return 0;
}

} // namespace hemuro::cli
