// Parameters and entries that take effect, or say that they do not: a parameter that no entry of the
// resolved scenario uses (an extending file replaced the section that did), a choice whose targets
// the command line sets, an extending file's robots cut by its base's robot_count.

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

using namespace hemuro::config;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

namespace {

const std::string fixtures = std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures/";

bool in_effect(const Scenario& s, const std::string& name) {
  for (const auto& p : s.parameters)
    if (p.decl.name == name) return p.in_effect;
  ADD_FAILURE() << "no parameter " << name;
  return false;
}

std::vector<std::string> warnings(const Scenario& s) {
  std::vector<std::string> out;
  for (const auto& w : s.warnings) out.push_back(w.what());
  return out;
}

TEST(ParameterEffects, EveryParameterOfAPlainScenarioTakesEffect) {
  const Scenario s = load_scenario(fixtures + "parameters.yaml");
  EXPECT_THAT(warnings(s), IsEmpty());
  for (const auto& p : s.parameters) EXPECT_TRUE(p.in_effect) << p.decl.name;
}

TEST(ParameterEffects, AReplacedSectionTakesItsParametersWithIt) {
  const Scenario s = load_scenario(fixtures + "extends_parameters/replaces_auction.yaml", {{"allocator", "contract_net"}});
  EXPECT_FALSE(in_effect(s, "allocator"));
  EXPECT_TRUE(in_effect(s, "fleet"));
  EXPECT_EQ(s.auction.allocator, "joint") << "the extending file's own auction";
  ASSERT_THAT(s.warnings, SizeIs(1));
  const ConfigError& w = s.warnings.front();
  EXPECT_EQ(w.file(), fixtures + "parameters.yaml");
  EXPECT_EQ(w.line(), 15);
  EXPECT_EQ(w.entry(), "parameters.allocator");
  EXPECT_THAT(w.message(), AllOf(HasSubstr("--set allocator=contract_net: parameter 'allocator' has no effect"),
                                 HasSubstr("parameters.yaml's auction: section used it, and "),
                                 HasSubstr("replaces_auction.yaml:5 replaces that section")));
}

TEST(ParameterEffects, AChoiceTakesEffectThroughWhatItSetsUnlessTheCommandLineSetsThat) {
  EXPECT_TRUE(in_effect(load_scenario(fixtures + "parameters.yaml", {{"pace", "tight"}}), "pace"));
  const Scenario s = load_scenario(fixtures + "parameters.yaml", {{"pace", "tight"}, {"deadline", "45"}});
  EXPECT_FALSE(in_effect(s, "pace"));
  EXPECT_TRUE(in_effect(s, "deadline"));
  EXPECT_THAT(warnings(s), ::testing::ElementsAre(AllOf(
                             HasSubstr("--set pace=tight: parameter 'pace' has no effect"),
                             HasSubstr("and the command line sets what its option 'tight' sets (deadline)"))));
}

TEST(ParameterEffects, AnExtendingFilesRobotsCutByTheBasesRobotCountAreReported) {
  const Scenario s = load_scenario(fixtures + "extends_parameters/own_robots.yaml", {{"rounds", "2"}});
  EXPECT_EQ(s.robots.size(), 2u);
  EXPECT_FALSE(in_effect(s, "start_battery")) << "the extending file's robots give their own battery";
  const auto w = warnings(s);
  EXPECT_THAT(w, ::testing::Contains(AllOf(
                   HasSubstr("own_robots.yaml:6: robots: lists 3 robots, but robot_count: 2 in "),
                   HasSubstr("parameters.yaml:22 keeps the first 2; it is $fleet, the parameter 'fleet' = 2: "
                             "--set fleet=3 takes them all"))));
  EXPECT_THAT(w, ::testing::Contains(AllOf(HasSubstr("own_robots.yaml:10: missions: lists 2 missions, and mission_rounds: 2"),
                                           HasSubstr("repeats them: 4 missions"))));
  EXPECT_THAT(warnings(load_scenario(fixtures + "extends_parameters/own_robots.yaml", {{"fleet", "3"}})),
              ::testing::ElementsAre(AllOf(HasSubstr("parameter 'start_battery' has no effect"),
                                           HasSubstr("parameters.yaml's robots: section used it, and ")),
                                     AllOf(HasSubstr("parameter 'emergency' has no effect"),
                                           HasSubstr("own_robots.yaml:10 replaces that section"))))
    << "with fleet=3 every robot listed runs; with rounds=1 the missions are not repeated";
}

} // namespace
