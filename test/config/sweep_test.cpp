// Sweeps: --sweep and --seeds texts, sweep files and their errors.

#include "config/config_error.hpp"
#include "config/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

using namespace hemuro::config;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

const std::string sweeps = std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures/sweeps/";

ConfigError error_loading(const std::string& file) {
  try {
    load_sweep_file(file);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << file << " loaded without an error";
  return ConfigError("", 0, "", "");
}

} // namespace

TEST(Sweep, AxisText) {
  const auto axis = parse_sweep_axis("robots=2,4");
  EXPECT_EQ(axis.name, "robots");
  EXPECT_THAT(axis.values, ElementsAre("2", "4"));
  EXPECT_THAT(parse_sweep_axis("allocator=joint").values, ElementsAre("joint"));
  EXPECT_THROW(parse_sweep_axis("robots"), std::invalid_argument);
  EXPECT_THROW(parse_sweep_axis("robots="), std::invalid_argument);
  EXPECT_THROW(parse_sweep_axis("robots=2,,4"), std::invalid_argument);
}

TEST(Sweep, SeedsText) {
  EXPECT_THAT(parse_seeds("1-5"), ElementsAre(1u, 2u, 3u, 4u, 5u));
  EXPECT_THAT(parse_seeds("7"), ElementsAre(7u));
  EXPECT_THAT(parse_seeds("1,4,9"), ElementsAre(1u, 4u, 9u));
  EXPECT_THAT(parse_seeds("1-2,10"), ElementsAre(1u, 2u, 10u));
  for (const char* bad : {"", "5-1", "a", "1-", "-3", "1,1", "2.5"}) EXPECT_THROW(parse_seeds(bad), std::invalid_argument) << bad;
  // The limit is the batch's, not each range's.
  EXPECT_EQ(parse_seeds("1-99999,200000").size(), 100000u);
  try {
    parse_seeds("1-99999,100001-199999");
    FAIL() << "two ranges of 99,999 are 199,998 seeds";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("more than 100000 seeds in all"));
  }
  EXPECT_THROW(parse_seeds("0-18446744073709551615"), std::invalid_argument);
  try {
    parse_seeds("1-3,x");
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'x' is not a seed"));
  }
}

TEST(Sweep, FileWithGroupsCommonAxesAndSeeds) {
  const Sweep s = load_sweep_file(sweeps + "two_groups.yaml");
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_THAT(s.groups[0].scenario, HasSubstr("test/config/fixtures/parameters.yaml"));
  EXPECT_EQ(s.groups[0].scenario.find(".."), std::string::npos) << "normalised";
  ASSERT_EQ(s.groups[0].axes.size(), 2u);
  EXPECT_EQ(s.groups[0].axes[0].name, "fleet");
  EXPECT_THAT(s.groups[0].axes[0].values, ElementsAre("1", "3"));
  EXPECT_TRUE(s.groups[1].axes.empty());
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_THAT(s.axes[0].values, ElementsAre("joint", "contract_net"));
  EXPECT_THAT(s.seeds, ElementsAre(1u, 2u, 3u));
}

TEST(Sweep, FileErrorsNameTheEntry) {
  auto e = error_loading(sweeps + "missing_scenario.yaml");
  EXPECT_EQ(e.entry(), "runs[0].scenario");
  EXPECT_EQ(e.line(), 2);
  EXPECT_THAT(e.message(), HasSubstr("no such file"));
  e = error_loading(sweeps + "bad_seeds.yaml");
  EXPECT_EQ(e.entry(), "seeds");
  EXPECT_THAT(e.message(), HasSubstr("'5-1' runs backwards"));
}

TEST(Sweep, CostsOfGroupsAndOfTheSweep) {
  const Sweep s = load_sweep_file(sweeps + "costs.yaml");
  ASSERT_EQ(s.groups.size(), 2u);
  ASSERT_TRUE(s.groups[0].cost.has_value());
  EXPECT_EQ(s.groups[0].cost->factor, 0.5);
  EXPECT_THAT(s.groups[0].cost->by, ElementsAre("fleet", "rounds"));
  EXPECT_FALSE(s.groups[1].cost.has_value()) << "the sweep's applies";
  ASSERT_TRUE(s.cost.has_value());
  EXPECT_EQ(s.cost->factor, 2.0);
  EXPECT_TRUE(s.cost->by.empty());
  const auto e = error_loading(sweeps + "bad_cost.yaml");
  EXPECT_EQ(e.entry(), "runs[0].cost");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.message(), HasSubstr("cost by 'rounds': not a swept parameter here"));
}
