// `hemuro compare`: allocators side by side on one scenario, beside the exact baseline.

#include "runtime/compare.hpp"
#include "run_files.hpp"

#include <gtest/gtest.h>

using namespace hemuro;

namespace {
const std::string hospital = std::string(HEMURO_SOURCE_DIR) + "/scenarios/hospital.yaml";
}

TEST(Compare, RowsPerAllocatorAboveTheExactBaseline) {
  runtime::CompareOptions options;
  options.allocators = {"contract_net", "joint"};
  options.seeds = {1, 2};
  options.settings = {{"robots", "2"}, {"rounds", "1"}};
  options.jobs = 2;
  options.out_dir = test::scratch("compare_test", "rows");
  const auto result = runtime::compare_allocators(hospital, options);

  ASSERT_EQ(result.rows.size(), 2u);
  EXPECT_EQ(result.batch.runs.size(), 4u);
  ASSERT_TRUE(result.baseline.has_value());
  const auto& exact = result.baseline->exact;
  EXPECT_LE(exact.lower_bound, exact.best.makespan + 1e-9);
  EXPECT_GT(exact.lower_bound, 0.0);
  const double bound = result.baseline->bound();
  EXPECT_EQ(bound, exact.optimal ? exact.best.makespan : exact.lower_bound);
  EXPECT_EQ(result.baseline->robots, 2u);
  for (const auto& r : result.batch.runs)
    EXPECT_GE(r.makespan_s, bound) << "no run is shorter than the baseline: run " << r.index;
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const auto& row = result.rows[i];
    SCOPED_TRACE(row.allocator);
    EXPECT_EQ(row.allocator, options.allocators[i]);
    EXPECT_EQ(row.runs, 2u);
    EXPECT_EQ(row.complete_runs, 2u);
    EXPECT_LE(row.makespan_min, row.makespan_median);
    EXPECT_LE(row.makespan_median, row.makespan_max);
    EXPECT_GT(row.energy_median, 0.0);
    EXPECT_GT(row.messages_median, 0.0);
    EXPECT_GT(row.idle_share, 0.0);
    EXPECT_LT(row.idle_share, 1.0);
    // The baseline bounds every run from below: no allocator beats it.
    EXPECT_GE(row.gap, 1.0 - 1e-9);
    EXPECT_NEAR(row.gap, row.makespan_median / bound, 1e-9);
  }
}

TEST(Compare, NoAllocatorIsAClearError) {
  runtime::CompareOptions options;
  options.out_dir = test::scratch("compare_test", "none");
  EXPECT_THROW(
    {
      try {
        runtime::compare_allocators(hospital, options);
      } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "compare: name at least one allocator");
        throw;
      }
    },
    std::invalid_argument);
}
