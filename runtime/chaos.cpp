#include "runtime/chaos.hpp"

#include "config/scenario_faults.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/parallel.hpp"

#include <chrono>
#include <cstdio>
#include <mutex>

namespace hemuro::runtime {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

} // namespace

std::uint64_t chaos_run_seed(std::uint64_t campaign_seed, std::size_t index) {
  return mix(campaign_seed * 0x9e3779b97f4a7c15ull + index + 1) % 1000000007ull + 1;
}

config::FaultSchedule chaos_schedule(const PreparedRun& run, std::uint64_t campaign_seed, std::size_t index,
                                     const config::ChaosOptions& options) {
  return config::random_schedule(chaos_run_seed(campaign_seed, index), config::fault_targets(run.scenario), options);
}

std::string replay_arguments(std::uint64_t seed, const config::FaultSchedule& s, double expires_after) {
  std::string out = "--seed " + std::to_string(seed);
  if (expires_after > 0) out += " --expires-after " + number(expires_after);
  for (const auto& f : s.faults) out += " --fault '" + config::describe(f) + "'";
  if (s.link.drop > 0) out += " --drop " + number(s.link.drop);
  if (s.link.delay > 0) out += " --delay " + number(s.link.delay);
  if (s.link.duplicate > 0) out += " --duplicate " + number(s.link.duplicate);
  if (s.link.reorder > 0) out += " --reorder " + number(s.link.reorder);
  return out;
}

double undisturbed_makespan(const PreparedRun& run) {
  RunOptions o;
  o.journal_sync = false;
  o.trace_samples = false;
  return run_scenario(run, o).summary.makespan_s;
}

ChaosReport run_chaos(const PreparedRun& run, const ChaosOptions& options) {
  ChaosReport report;
  std::mutex mutex;
  std::size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  report.max_failed_share = options.max_failed_share;
  for_each_parallel(options.runs, options.jobs, [&](std::size_t i) {
    if (interrupt_requested()) return;
    RunOptions o;
    o.seed = chaos_run_seed(options.seed, i);
    o.faults = chaos_schedule(run, options.seed, i, options.schedules);
    o.journal_sync = false;  // an actor's crash needs the journal in the OS, not on the disk
    o.trace_samples = false;
    o.expires_after = options.expires_after;
    const RunResult result = run_scenario(run, o);
    if (result.summary.end_reason == "interrupted") return;  // it did not run to its end: not counted
    ChaosFailure failure;
    const bool failed = !result.summary.verdict.ok();
    if (failed && !options.keep_dir.empty()) {
      // The failing run again, with its outputs kept: the same seed and schedule replay it exactly.
      failure.kept = options.keep_dir / ("run-" + std::to_string(i));
      RunOptions keep = o;
      keep.out_dir = failure.kept;
      keep.trace_samples = true;
      run_scenario(run, keep);
    }
    std::lock_guard lock{mutex};
    for (const auto& [kind, n] : result.summary.faults_injected) report.faults_by_kind[kind] += n;
    for (const auto& [kind, n] : result.summary.link_faults) report.faults_by_kind["link_" + kind] += n;
    for (const auto& v : result.summary.verdict.violations) ++report.violations_by_invariant[v.invariant];
    ++report.runs;
    report.missions.add(result.summary);
    report.restarts += result.summary.restarts;
    if (failed) {
      ++report.violations;
      failure.run = i;
      failure.seed = *o.seed;
      failure.schedule = result.faults;
      failure.violations = result.summary.verdict.violations;
      failure.replay = replay_arguments(*o.seed, result.faults, options.expires_after);
      report.failures.push_back(std::move(failure));
    }
    ++done;
    if (options.on_progress) options.on_progress(done, options.runs);
  });
  std::sort(report.failures.begin(), report.failures.end(),
            [](const ChaosFailure& a, const ChaosFailure& b) { return a.run < b.run; });
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.interrupted = interrupt_requested();
  check_failed_share(report);
  return report;
}

void CampaignMissions::add(const RunSummary& s) {
  add(CampaignMissions{s.missions_declared, s.missions_completed, s.missions_failed, s.missions_failed_by_reason,
                       s.missions_cancelled, s.missions_lost, s.missions_unfinished});
}

void CampaignMissions::add(const CampaignMissions& o) {
  missions += o.missions;
  completed += o.completed;
  failed += o.failed;
  for (const auto& [reason, n] : o.failed_by_reason) failed_by_reason[reason] += n;
  cancelled += o.cancelled;
  lost += o.lost;
  unfinished += o.unfinished;
}

void check_failed_share(ChaosReport& report) {
  if (report.missions.failed_share() <= report.max_failed_share) return;
  ++report.violations;
  ++report.violations_by_invariant["failed_share"];
}

} // namespace hemuro::runtime
