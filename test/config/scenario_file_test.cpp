#include "config/config_error.hpp"
#include "config/model_file.hpp"
#include "config/scenario_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

using namespace hemuro::config;
using ::testing::HasSubstr;

namespace {

const std::string fixtures = std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures/";

// Loads and resolves a fixture; returns the error it must raise.
ConfigError error_of(const std::string& name) {
  try {
    Scenario s = load_scenario(fixtures + name);
    resolve_positions(s, {});
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << name << " loaded without an error";
  return ConfigError("", 0, "", "");
}

} // namespace

TEST(ScenarioFile, LoadsTheBaseFixture) {
  Scenario s = load_scenario(fixtures + "base.yaml");
  resolve_positions(s, {});
  EXPECT_EQ(s.name, "fixture");
  EXPECT_EQ(s.seed, 3u);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_EQ(s.robots[0].start.value, (hemuro::planning::Position{0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.robots[0].battery, 80.0);
  ASSERT_EQ(s.stations.size(), 1u);
  ASSERT_EQ(s.stations[0].spots.size(), 3u) << "the original's three spots by default";
  EXPECT_EQ(s.stations[0].spots[1].spec.position, (hemuro::planning::Position{6, 5, 0}));
  ASSERT_EQ(s.missions.size(), 1u);
  EXPECT_EQ(s.missions[0].id, "M01");
  EXPECT_EQ(s.missions[0].goals[0].value, (hemuro::planning::Position{10, 0, 0}));
  EXPECT_EQ(s.auction.allocator, "joint");
  EXPECT_DOUBLE_EQ(s.auction.bid_window, 5.0);
}

TEST(ScenarioFile, TheShippedScenariosLoad) {
  for (const char* name : {"empty.yaml", "empty_32.yaml"}) {
    Scenario s = load_scenario(std::string{HEMURO_SOURCE_DIR} + "/scenarios/" + name);
    resolve_positions(s, {});
    EXPECT_EQ(s.robots.size(), 2u) << name;
  }
  Scenario s32 = load_scenario(std::string{HEMURO_SOURCE_DIR} + "/scenarios/empty_32.yaml");
  EXPECT_EQ(s32.missions.size(), 32u);
  EXPECT_EQ(s32.missions.back().id, "M32");
  EXPECT_DOUBLE_EQ(s32.robots[0].battery, 60.0);
  EXPECT_EQ(s32.stations.size(), 2u) << "inherited from empty.yaml";
}

TEST(ScenarioErrors, MalformedYamlNamesTheFileAndLine) {
  const ConfigError e = error_of("malformed.yaml");
  EXPECT_THAT(e.file(), HasSubstr("malformed.yaml"));
  EXPECT_GT(e.line(), 0);
  EXPECT_THAT(e.message(), HasSubstr("not valid YAML"));
}

TEST(ScenarioErrors, UnknownTaskNamesTheMissionEntry) {
  const ConfigError e = error_of("unknown_task.yaml");
  EXPECT_THAT(e.file(), HasSubstr("unknown_task.yaml"));
  EXPECT_EQ(e.entry(), "missions[1].task");
  EXPECT_EQ(e.line(), 4);
  EXPECT_THAT(e.message(), HasSubstr("no robot in this scenario can do task 'flyToTheMoon'"));
}

TEST(ScenarioErrors, UnknownModelNamesTheRobotEntry) {
  const ConfigError e = error_of("unknown_model.yaml");
  EXPECT_THAT(e.file(), HasSubstr("unknown_model.yaml"));
  EXPECT_EQ(e.entry(), "robots[1].model");
  EXPECT_THAT(e.message(), HasSubstr("unknown model 'hovercraft' (models listed: generic_ugv)"));
}

TEST(ScenarioErrors, NegativeDeadlineIsRejected) {
  const ConfigError e = error_of("negative_deadline.yaml");
  EXPECT_EQ(e.entry(), "missions[0].deadline");
  EXPECT_THAT(e.message(), HasSubstr("must be between 0.001 and 1000000 (got -5)"));
}

TEST(ScenarioErrors, UnknownPositionNamesTheGoal) {
  const ConfigError e = error_of("unknown_position.yaml");
  EXPECT_THAT(e.file(), HasSubstr("unknown_position.yaml"));
  EXPECT_EQ(e.entry(), "missions[1].goals[0]");
  EXPECT_THAT(e.message(), HasSubstr("unknown position 'Room99' (known: A, B, CS)"));
}

TEST(ScenarioErrors, DecompositionFailingItsCheckNamesTheModelFileAndTask) {
  const ConfigError e = error_of("bad_decomposition.yaml");
  EXPECT_THAT(e.file(), HasSubstr("bad_flight_model.yaml"));
  EXPECT_EQ(e.entry(), "tasks.checkPosition");
  EXPECT_THAT(e.message(), HasSubstr("step 2 'goTo' flies before takeOff"));
}

TEST(ScenarioErrors, GoalCountMustFitTheDecomposition) {
  const ConfigError e = error_of("wrong_goal_count.yaml");
  EXPECT_EQ(e.entry(), "missions[0].goals");
  EXPECT_THAT(e.message(), HasSubstr("needs 2 goal(s) for model 'generic_ugv', got 1"));
}

TEST(ScenarioErrors, TyposInKeysAreCaught) {
  const ConfigError e = error_of("typo_key.yaml");
  EXPECT_EQ(e.entry(), "missions[0].deadlin");
  EXPECT_THAT(e.message(), HasSubstr("unknown key"));
}

TEST(ScenarioErrors, OwnerMustBeAnAgent) {
  const ConfigError e = error_of("unknown_owner.yaml");
  EXPECT_EQ(e.entry(), "missions[0].owner");
  EXPECT_THAT(e.message(), HasSubstr("no station or robot named 'Nobody'"));
}

TEST(ScenarioErrors, BatteryOutOfRange) {
  const ConfigError e = error_of("battery_out_of_range.yaml");
  EXPECT_EQ(e.entry(), "robots[0].battery");
  EXPECT_THAT(e.message(), HasSubstr("between 0 and 100 (got 140)"));
}

TEST(ScenarioFile, EstimatesAreTheThesisUnlessCalibrated) {
  EXPECT_FALSE(load_scenario(fixtures + "base.yaml").auction.calibrated_estimates);
  EXPECT_TRUE(load_scenario(fixtures + "calibrated_estimates.yaml").auction.calibrated_estimates);
  const ConfigError e = error_of("unknown_estimates.yaml");
  EXPECT_EQ(e.entry(), "auction.estimates");
  EXPECT_THAT(e.message(), HasSubstr("unknown estimates 'exact' (known: thesis, calibrated)"));
}

TEST(ScenarioErrors, MissingModelFileNamesTheListEntry) {
  const ConfigError e = error_of("missing_model_file.yaml");
  EXPECT_EQ(e.entry(), "models[0]");
  EXPECT_THAT(e.message(), HasSubstr("no_such_model.yaml' does not exist"));
}

TEST(ScenarioErrors, MissingScenarioFile) {
  const ConfigError e = error_of("does_not_exist.yaml");
  EXPECT_THAT(e.message(), HasSubstr("no such file"));
}

TEST(ModelFile, ShippedModelsLoadWithTheirDecompositions) {
  const std::string dir = std::string{HEMURO_SOURCE_DIR} + "/models/";
  const auto clover = load_robot_model(dir + "clover.yaml");
  EXPECT_EQ(clover.category, hemuro::planning::Category::uav);
  ASSERT_TRUE(clover.can_do("inspectArea"));
  EXPECT_EQ(clover.tasks.at("inspectArea").steps.size(), 14u) << "arm, takeOff, (goTo, takePicture) x5, goToBasis, land";
  EXPECT_TRUE(clover.tasks.at("emergencyLanding").starts_airborne);
  const auto rosbot = load_robot_model(dir + "rosbot2.yaml");
  EXPECT_EQ(rosbot.tasks.at("inspectArea").steps.size(), 11u);
  EXPECT_DOUBLE_EQ(rosbot.atomic_tasks.at("moveBaseGoal").cost_per_m, 0.09921);
  const auto p3dx = load_robot_model(dir + "p3dx.yaml");
  EXPECT_TRUE(p3dx.can_do("deliverBigSample"));
  EXPECT_FALSE(p3dx.can_do("measureTemperature"));
  const auto generic = load_robot_model(dir + "generic_ugv.yaml");
  EXPECT_DOUBLE_EQ(generic.atomic_tasks.at("pickUp").duration, 2.0) << "thesis Table 2";
  EXPECT_THAT(generic.urdf, HasSubstr("urdf/generic_ugv.urdf"));
}

namespace {

// base.yaml with `robots` generic UGVs and an auction section `auction` (none when empty).
std::string fleet_of(std::size_t robots, const std::string& auction) {
  const std::string dir = std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures";
  const std::string file = ::testing::TempDir() + "fleet_" + std::to_string(robots) + "_" +
                           std::to_string(std::hash<std::string>{}(auction)) + ".yaml";
  std::string text = "extends: " + dir + "/base.yaml\nrobots:\n";
  for (std::size_t i = 0; i < robots; ++i) text += "  - {name: R" + std::to_string(i) + ", model: generic_ugv, start: A}\n";
  if (!auction.empty()) text += "auction: " + auction + "\n";
  std::ofstream(file) << text;
  return file;
}

} // namespace

TEST(ScenarioFile, OfferToDefaultsToEveryRobotInSmallFleetsAndTheEightBestInLargeOnes) {
  EXPECT_EQ(load_scenario(fleet_of(2, "")).auction.offer_to, 0u) << "the thesis's fleets: every robot";
  EXPECT_EQ(load_scenario(fleet_of(16, "")).auction.offer_to, 0u);
  EXPECT_EQ(load_scenario(fleet_of(17, "")).auction.offer_to, 8u);
  EXPECT_EQ(load_scenario(fleet_of(17, "{offer_to: auto}")).auction.offer_to, 8u);
  EXPECT_EQ(load_scenario(fleet_of(17, "{offer_to: 0}")).auction.offer_to, 0u) << "a file that says 0 calls everybody";
  EXPECT_EQ(load_scenario(fleet_of(3, "{offer_to: 2}")).auction.offer_to, 2u);
  EXPECT_EQ(load_scenario(fleet_of(3, "{bid_window: 4}")).auction.offer_to, 0u) << "an auction section without it";
}
