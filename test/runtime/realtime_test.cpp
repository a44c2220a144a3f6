// The same actors on CAF's threaded scheduler against the wall clock, under
// faults: what the ThreadSanitizer build runs (ctest -L realtime).

#include "config/fault_schedule.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gtest/gtest.h>

using namespace hemuro;

namespace {

config::FaultSpec fault(const std::string& text) { return std::get<config::FaultSpec>(config::parse_fault(text)); }

std::string violations(const runtime::RunResult& r) {
  std::string out;
  for (const auto& v : r.summary.verdict.violations) out += v.invariant + ": " + v.detail + "\n";
  return out;
}

// A sanitizer build runs 5-15 times slower: the wall clock it keeps pace with goes slower too, so
// that timers still fire when the simulated time says.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr double build_slowdown = 10.0;
#else
constexpr double build_slowdown = 1.0;
#endif

runtime::RunResult realtime(const std::string& scenario, std::vector<std::string> faults, config::LinkFaultSpec link,
                            double factor) {
  factor /= build_slowdown;
  const auto prepared = runtime::prepare_run(std::string{HEMURO_SOURCE_DIR} + "/scenarios/" + scenario);
  runtime::RunOptions o;
  o.realtime = factor;
  o.journal_sync = false;
  for (const auto& f : faults) o.faults.faults.push_back(fault(f));
  o.faults.link = link;
  return runtime::run_scenario(prepared, o);
}

} // namespace

TEST(RealTime, CrashesKillsAndLostMessagesAreRecoveredOnThreads) {
  const auto r = realtime("empty.yaml",
                          {"crash Robo0 at 8", "kill-owner CStation1 at 12", "kill directory at 14", "crash logger at 3",
                           "stall Robo1 at 20 for 5"},
                          {0.02, 0.2, 0.02, 0.02}, 20.0);
  const auto& s = r.summary;
  EXPECT_EQ(s.end_reason, "all_missions_done");
  EXPECT_EQ(s.missions_completed, 4u);
  EXPECT_GE(s.restarts, 3u);
  EXPECT_TRUE(s.verdict.ok()) << violations(r);
}

TEST(RealTime, ChargingAndRedirectionsOnThreads) {
  const auto r = realtime("empty_32.yaml", {"kill CStation1 at 60", "drain Robo1 at 30 by 40"}, {}, 60.0);
  const auto& s = r.summary;
  EXPECT_EQ(s.missions_completed, 32u);
  EXPECT_GE(s.charging_requests, 1u);
  EXPECT_TRUE(s.verdict.ok()) << violations(r);
}
