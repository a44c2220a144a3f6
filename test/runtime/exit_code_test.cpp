// The exit code a run's summary calls for: a broken invariant ranks above missions left open.

#include "runtime/run_summary.hpp"

#include <gtest/gtest.h>

using namespace hemuro;

namespace {

runtime::RunSummary summary(std::size_t unfinished, std::vector<std::string> broken, std::string end = "max_time") {
  runtime::RunSummary s;
  s.end_reason = std::move(end);
  s.missions_unfinished = unfinished;
  for (auto& b : broken) s.verdict.violations.push_back({b, 1.0, "detail"});
  return s;
}

} // namespace

TEST(ExitCode, ABrokenInvariantRanksAboveMissionsLeftOpen) {
  EXPECT_EQ(runtime::exit_code(summary(0, {}, "all_missions_done")), 0);
  EXPECT_EQ(runtime::exit_code(summary(3, {})), 2);
  EXPECT_EQ(runtime::exit_code(summary(3, {"terminated"})), 2) << "terminated says only what 2 says";
  EXPECT_EQ(runtime::exit_code(summary(3, {"single_executor", "terminated"})), 3)
    << "a run with violations and open missions exits 3";
  EXPECT_EQ(runtime::exit_code(summary(0, {"mission_ends_once"}, "all_missions_done")), 3);
  EXPECT_EQ(runtime::exit_code(summary(3, {"single_executor"}, "interrupted")), 130);
}
