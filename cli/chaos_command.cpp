#include "cli/commands.hpp"
#include "cli/settings.hpp"

#include "cli/arguments.hpp"
#include "cli/interrupt.hpp"
#include "cluster/node_chaos.hpp"
#include "runtime/chaos.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run_actors.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

namespace hemuro::cli {

namespace {

// What the campaign's missions came to, and the share that failed against its threshold.
void print_missions(const runtime::CampaignMissions& m, double max_failed_share) {
  std::printf("missions %zu completed %zu failed %zu lost %zu unfinished %zu cancelled %zu\n", m.missions, m.completed,
              m.failed, m.lost, m.unfinished, m.cancelled);
  for (const auto& [reason, n] : m.failed_by_reason)
    std::printf("failed_by_reason %s %llu\n", reason.c_str(), static_cast<unsigned long long>(n));
  std::printf("failed_share %.4f (at most %g: --max-failed-share)%s\n", m.failed_share(), max_failed_share,
              m.failed_share() > max_failed_share ? ": VIOLATED" : "");
}

// 3 above 2: a broken invariant (or too many failed missions) says more than missions left open.
int campaign_exit(bool interrupted, std::size_t violations, const runtime::CampaignMissions& m) {
  if (interrupted) return interrupted_exit;
  if (violations > 0) return 3;
  return m.lost + m.unfinished > 0 ? 2 : 0;
}

// `chaos --nodes N`: distributed runs under random node faults (cluster/node_chaos.hpp), --jobs at once.
int node_chaos(const ChaosArgs& args, const runtime::PreparedRun& run) {
  const std::size_t robots = run.scenario.robots.size();
  const unsigned others = args.owners_node ? 2 : 1;  // the world node, and the owners node when asked
  if (args.nodes < others + 2 || args.nodes - others > robots)
    throw UsageError("--nodes " + std::to_string(args.nodes) + ": node chaos needs at least 2 robots nodes, one robot "
                     "each at least (" + std::to_string(others + 2) + " to " + std::to_string(robots + others) +
                     " nodes for this scenario" + (args.owners_node ? ", with the owners node" : "") + ")");
  cluster::NodeChaosOptions o;
  o.program = std::filesystem::read_symlink("/proc/self/exe");
  o.scenario = args.scenario;
  o.settings = args.settings;
  o.deal.resize(args.nodes - others);
  if (args.owners_node) o.owners = runtime::owner_names(run.scenario);
  for (std::size_t i = 0; i < robots; ++i) o.deal[i % o.deal.size()].push_back(run.scenario.robots[i].name);
  o.runs = args.runs;
  o.jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  o.seed = args.seed;
  o.realtime = args.realtime;
  const double makespan = runtime::undisturbed_makespan(run);
  o.horizon = std::max(10.0, makespan);
  // Every mission has an absolute deadline, so every schedule has an end; past it (and a margin) the run
  // is stopped and counted as failed.
  o.expires_after = args.expires_after > 0 ? args.expires_after : 3.0 * makespan + 300.0;
  double latest_offer = 0.0;
  for (const auto& m : run.scenario.missions) latest_offer = std::max(latest_offer, m.offer_at);
  o.wall_limit = (latest_offer + o.expires_after + 2.0 * run.scenario.auction.watchdog_grace + 60.0) / args.realtime + 30.0;
  o.max_failed_share = args.max_failed_share;
  o.out = args.out.empty() ? std::filesystem::path("out") / ("chaos-nodes-" + run.scenario.name) : std::filesystem::path(args.out);
  const auto report = cluster::run_node_chaos(o, [](const cluster::NodeChaosRun& r) {
    std::string faults;
    for (const auto& f : r.faults) faults += (faults.empty() ? "" : "; ") + f;
    std::printf("run %zu: %s: %s\n", r.index, faults.empty() ? "no fault" : faults.c_str(), r.ok() ? "ok" : "FAILED");
    std::fflush(stdout);
  });
  std::printf("runs %zu\n", report.runs);
  std::printf("wall_s %.2f\n", report.wall_s);
  print_missions(report.missions, report.max_failed_share);
  for (const auto& [kind, n] : report.faults_by_kind) std::printf("faults_injected %s %zu\n", kind.c_str(), n);
  std::printf("rejoins %zu\n", report.rejoins);
  for (const auto& f : report.failures) {
    std::printf("\nrun %zu failed:\n", f.index);
    for (const auto& v : f.violations) std::printf("  %s\n", v.c_str());
    for (const auto& c : f.cuts) {
      std::string what = c.made ? "made" : "not made";
      if (c.node_ended_s >= 0) what += ", " + c.cut.node + " ended with code " + std::to_string(c.node_exit);
      if (c.healed) what += ", healed";
      if (!c.rejoined.empty()) what += ", its robots rejoined on " + c.rejoined;
      std::printf("  cut '%s': %s\n", c.cut.text.c_str(), what.c_str());
    }
    std::printf("  kept in %s\n  replay: hemuro run %s --nodes %u%s --realtime=%g", f.kept.string().c_str(),
                args.scenario.c_str(), args.nodes, args.owners_node ? " --owners-node" : "", args.realtime);
    for (const auto& s : args.settings) std::printf(" --set %s", s.c_str());
    for (const auto& x : f.faults) std::printf(" --node-fault '%s'", x.c_str());
    std::printf("\n");
  }
  std::printf("violations %zu\n", report.violations);
  return campaign_exit(report.interrupted, report.violations, report.missions);
}

} // namespace

int chaos_command(const ChaosArgs& args) {
  stop_on_signals();
  const runtime::PreparedRun run = runtime::prepare_run(args.scenario, parse_settings(args.settings));
  if (args.nodes > 0) return node_chaos(args, run);
  if (args.owners_node) throw UsageError("--owners-node: needs --nodes N (node chaos)");
  runtime::ChaosOptions options;
  options.runs = args.runs;
  options.jobs = args.jobs;
  options.seed = args.seed;
  options.schedules.max_faults = args.max_faults;
  // Faults fall within the time the scenario's missions take undisturbed.
  const double makespan = runtime::undisturbed_makespan(run);
  options.schedules.horizon = std::max(10.0, makespan);
  options.expires_after = args.expires_after > 0 ? args.expires_after : 3.0 * makespan + 300.0;
  options.keep_dir = args.out.empty() ? std::filesystem::path("out") / ("chaos-" + run.scenario.name)
                                      : std::filesystem::path(args.out);
  options.max_failed_share = args.max_failed_share;
  const bool tty = isatty(STDOUT_FILENO) != 0;
  std::mutex mutex;
  if (tty)
    options.on_progress = [&](std::size_t done, std::size_t total) {
      std::lock_guard lock{mutex};
      std::printf("\r\033[K[%zu/%zu] schedules", done, total);
      std::fflush(stdout);
    };
  const runtime::ChaosReport r = runtime::run_chaos(run, options);
  if (tty) std::printf("\r\033[K");

  std::printf("runs %zu\n", r.runs);
  std::printf("wall_s %.2f\n", r.wall_s);
  std::printf("schedules_per_second %.1f\n", r.wall_s > 0 ? static_cast<double>(r.runs) / r.wall_s : 0.0);
  print_missions(r.missions, r.max_failed_share);
  std::printf("restarts %llu\n", static_cast<unsigned long long>(r.restarts));
  for (const auto& [kind, n] : r.faults_by_kind)
    std::printf("faults_injected %s %llu\n", kind.c_str(), static_cast<unsigned long long>(n));
  for (const auto& [invariant, n] : r.violations_by_invariant)
    std::printf("violations_by_invariant %s %llu\n", invariant.c_str(), static_cast<unsigned long long>(n));
  for (const auto& f : r.failures) {
    std::printf("\nrun %zu broke %zu invariant(s):\n", f.run, f.violations.size());
    for (const auto& v : f.violations) std::printf("  %s at %.2f s: %s\n", v.invariant.c_str(), v.time, v.detail.c_str());
    if (!f.kept.empty()) std::printf("  kept in %s (history.jsonl, events.log, summary.json)\n", f.kept.string().c_str());
    std::printf("  replay: hemuro run %s %s\n", args.scenario.c_str(), f.replay.c_str());
  }
  if (r.interrupted) std::printf("interrupted: the runs that ran to their end are counted\n");
  std::printf("violations %zu\n", r.violations);
  return campaign_exit(r.interrupted, r.violations, r.missions);
}

} // namespace hemuro::cli
