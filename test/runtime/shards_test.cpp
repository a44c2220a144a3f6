// Shards of a batch's plan: the partition (balanced, by cost where the sweep says so, stable when the
// count changes), --shard's text, and the runs' identities that resume and merge go by.

#include "config/sweep.hpp"
#include "runtime/batch_identity.hpp"
#include "runtime/batch_plan.hpp"
#include "runtime/shards.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

using namespace hemuro;
using ::testing::HasSubstr;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

std::vector<runtime::BatchRun> seeds(std::size_t n, const std::string& scenario = "empty.yaml") {
  std::vector<runtime::BatchRun> plan;
  for (std::size_t s = 1; s <= n; ++s) plan.push_back({scenario, {}, s});
  return plan;
}

std::vector<double> loads(const std::vector<runtime::BatchRun>& plan, const std::vector<std::size_t>& shard_of,
                          std::size_t count) {
  std::vector<double> load(count, 0.0);
  for (std::size_t i = 0; i < plan.size(); ++i) load.at(shard_of[i]) += plan[i].cost;
  return load;
}

} // namespace

TEST(Shards, TheTextIsIOfN) {
  EXPECT_EQ(runtime::parse_shard("2/4"), (runtime::Shard{1, 4}));
  EXPECT_EQ(runtime::shard_text({1, 4}), "2/4");
  EXPECT_EQ(runtime::shard_folder({1, 4}), "2-of-4");
  for (const char* bad : {"", "2", "0/4", "5/4", "a/4", "2/", "/4", "2/0", "1/10001", "-1/4", "2/4/1"}) {
    try {
      runtime::parse_shard(bad);
      ADD_FAILURE() << "'" << bad << "' was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string{"--shard "} + bad + ":"));
    }
  }
}

TEST(Shards, EveryRunIsInOneShardAndEqualCostsSplitEvenly) {
  for (const std::size_t runs : {16u, 17u, 100u, 3u}) {
    const auto plan = seeds(runs);
    const auto shard_of = runtime::assign_shards(plan, 4);
    ASSERT_EQ(shard_of.size(), runs);
    const auto load = loads(plan, shard_of, 4);
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    EXPECT_LE(*hi - *lo, 1.0) << runs << " runs";
    EXPECT_EQ(runtime::assign_shards(plan, 4), shard_of) << "the same on every machine";
  }
  EXPECT_EQ(loads(seeds(16), runtime::assign_shards(seeds(16), 4), 4), (std::vector<double>{4, 4, 4, 4}));
  EXPECT_EQ(runtime::assign_shards(seeds(5), 1), (std::vector<std::size_t>(5, 0)));
}

TEST(Shards, CostsAreBalancedWithinOneRun) {
  config::Sweep sweep;
  sweep.groups = {{"hospital.yaml", {{"rounds", {"1", "2", "4"}}, {"robots", {"2", "4"}}}, config::SweepCost{1.0, {"rounds", "robots"}}}};
  for (std::uint64_t s = 1; s <= 10; ++s) sweep.seeds.push_back(s);
  const auto plan = runtime::plan_batch(sweep);
  ASSERT_EQ(plan.size(), 60u);
  EXPECT_EQ(plan.front().cost, 2.0);
  EXPECT_EQ(plan.back().cost, 16.0);
  double total = 0, heaviest = 0;
  for (const auto& r : plan) total += r.cost, heaviest = std::max(heaviest, r.cost);
  for (const std::size_t n : {3u, 4u, 7u}) {
    const auto load = loads(plan, runtime::assign_shards(plan, n), n);
    for (double l : load) EXPECT_LE(l, total / static_cast<double>(n) + heaviest) << n << " shards";
    EXPECT_GE(*std::min_element(load.begin(), load.end()), total / static_cast<double>(n) - heaviest) << n << " shards";
  }
  sweep.groups[0].cost = config::SweepCost{1.0, {"allocator"}};
  EXPECT_THROW(runtime::plan_batch(sweep), std::invalid_argument) << "a cost by what is not swept";
}

// Going from 4 machines to 5 (or back), most runs stay where they were: ideally 4 in 5.
TEST(Shards, MostRunsKeepTheirShardWhenTheCountChanges) {
  const auto plan = seeds(1000);
  const auto four = runtime::assign_shards(plan, 4), five = runtime::assign_shards(plan, 5);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) kept += four[i] == five[i];
  EXPECT_GE(kept, 700u) << "of 1000 runs (round robin would keep 200, contiguous blocks about 500)";
  const auto three = runtime::assign_shards(plan, 3);
  kept = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) kept += four[i] == three[i];
  EXPECT_GE(kept, 650u) << "of 1000 runs, from 4 shards to 3 (ideally 750)";
}

TEST(Shards, ARunsIdentityIsItsFilesValuesAndSeed) {
  const std::string empty = source + "/scenarios/empty.yaml", hospital = source + "/scenarios/hospital.yaml";
  const auto digest = runtime::scenario_files_digest(empty);
  EXPECT_EQ(digest.size(), 16u);
  EXPECT_EQ(runtime::scenario_files_digest(empty), digest);
  EXPECT_NE(runtime::scenario_files_digest(hospital), digest);
  // warehouse_ugv.yaml extends warehouse.yaml: both files count.
  EXPECT_NE(runtime::scenario_files_digest(source + "/scenarios/warehouse_ugv.yaml"),
            runtime::scenario_files_digest(source + "/scenarios/warehouse.yaml"));
  const runtime::BatchRun a{empty, {}, 1}, b{empty, {}, 2}, c{hospital, {{"robots", "4"}}, 1}, d{hospital, {{"robots", "2"}}, 1};
  EXPECT_NE(runtime::run_identity(a, digest), runtime::run_identity(b, digest));
  EXPECT_NE(runtime::run_identity(c, digest), runtime::run_identity(d, digest));
  const auto ids = runtime::run_identities({a, b});
  EXPECT_EQ(ids[0], runtime::run_identity(a, digest));
  EXPECT_NE(runtime::sweep_digest(ids), runtime::sweep_digest({ids[0]}));
  EXPECT_EQ(runtime::hemuro_version(), "0.1.0");
}
