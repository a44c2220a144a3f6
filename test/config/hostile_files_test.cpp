// Issue 9: hostile scenario and model files give a ConfigError naming the file, the line and the
// entry, before anything large is built; legitimate files at the limits still load.

#include "config/config_error.hpp"
#include "config/limits.hpp"
#include "config/memory_estimate.hpp"
#include "config/model_file.hpp"
#include "config/scenario_file.hpp"
#include "config/workload.hpp"
#include "test/config/hostile_inputs.hpp"
#include "test/physics/asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::config {
namespace {

namespace fs = std::filesystem;
using physics::test::ScratchDir;
using ::testing::HasSubstr;
using test::hostile::scenario;

class HostileFile : public ::testing::TestWithParam<test::hostile::Case> {};

TEST_P(HostileFile, IsRejectedNamingFileLineAndEntry) {
  const auto& c = GetParam();
  ScratchDir dir;
  const auto written = c.write(dir.path());
  try {
    Scenario s = load_scenario(written.scenario.string());
    resolve_positions(s, {});
    FAIL() << c.name << " loaded without an error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(fs::path(e.file()).lexically_normal(), written.error_file.lexically_normal()) << e.what();
    EXPECT_EQ(e.line(), written.line) << e.what();
    EXPECT_EQ(e.entry(), c.entry) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(c.message));
  }
}

INSTANTIATE_TEST_SUITE_P(Issue9, HostileFile, ::testing::ValuesIn(test::hostile::cases()),
                         [](const auto& info) { return info.param.name; });

Scenario load(const ScratchDir& dir, const std::string& text) {
  return load_scenario(test::hostile::write_file(dir.path() / "scenario.yaml", text).string());
}

TEST(ScenarioLimits, FortyThousandMissionsOfAShortScenarioLoadUntilTheDefaultMaxTime) {
  ScratchDir dir;
  const Scenario s = load(dir, scenario({{"mission_rounds", "40000"}}));
  EXPECT_EQ(s.missions.size(), 40000u);
  EXPECT_EQ(s.missions.back().id, "M40000");
  EXPECT_EQ(s.max_time, 36000.0) << "no bound on the time a run may take: it ends with its missions";
  EXPECT_GT(s.memory_estimate, 40000 * 1024.0) << "and the memory it will need is stated";
}

TEST(ScenarioLimits, TheTimerLoadCountsEverySourcePerSimulatedSecond) {
  ScratchDir dir;
  const Scenario s = load(dir, scenario({{"run", "{max_time: 1000000}"}, {"status", "{period: 0.01}"}}));
  const auto load = timer_load(s);
  ASSERT_EQ(load.size(), 5u);
  EXPECT_EQ(load.front().entry, "status.period");
  EXPECT_DOUBLE_EQ(load.front().rate, 100.0);
  // 1 robot: status every 0.01 s, 20 Hz steps, checks every 5 s, ticks every 1 s; 1 mission every 5 + 5 s.
  EXPECT_DOUBLE_EQ(total_rate(load), 100.0 + 20.0 + 0.2 + 1.0 + 0.1);
}

TEST(ScenarioLimits, TheMemoryEstimateGrowsWithTheCountsAndIsRefusedPastTheMachine) {
  const MemoryEstimate small = estimate_memory({10, 1, 3, 100});
  const MemoryEstimate large = estimate_memory({10000, 1000, 3000, 100000});
  EXPECT_GT(large.bytes, small.bytes);
  EXPECT_THAT(large.detail, HasSubstr("10000 robots x "));
  input::MachineMemory machine;
  machine.limit = 1ull << 30;
  machine.limited_by = "the address-space limit (ulimit -v), less what this process has mapped";
  EXPECT_EQ(memory_problem(small, machine), "");
  EXPECT_THAT(memory_problem(large, machine),
              HasSubstr("more than the 1.0 GB this process may use (the address-space limit (ulimit -v)"));
  machine.limit = 0;  // unknown: no bound
  EXPECT_EQ(memory_problem(large, machine), "");
}

TEST(ScenarioLimits, NamesMustBeSafeOrAreMadeSafe) {
  ScratchDir dir;
  EXPECT_EQ(load(dir, scenario({{"name", "hospital-2.v3_x"}})).name, "hospital-2.v3_x");
  std::string text = scenario();
  text.erase(0, text.find('\n') + 1);  // no name: the file's stem, made a safe folder name
  const auto file = test::hostile::write_file(dir.path() / "my scenario (copy).yaml", text);
  EXPECT_EQ(load_scenario(file.string()).name, "my_scenario__copy_");
  const auto hidden = test::hostile::write_file(dir.path() / "..yaml", text);
  EXPECT_EQ(load_scenario(hidden.string()).name, "s.");
  for (const char* bad : {".hidden", "a/b", "\"a b\"", "''"}) {
    try {
      load(dir, scenario({{"name", bad}}));
      ADD_FAILURE() << bad << " was accepted as a scenario name";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.entry(), "name");
      EXPECT_THAT(e.message(), HasSubstr("a scenario name names its output folder"));
    }
  }
}

TEST(ScenarioLimits, CoordinatesAndYawAreBounded) {
  ScratchDir dir;
  try {
    load(dir, scenario({{"positions", "\n  A: [0, 0]\n  B: [1e300, 0]\n  CS: [5, 5]"}}));
    FAIL() << "a coordinate of 1e300 m was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.entry(), "positions.B[0]");
    EXPECT_THAT(e.message(), HasSubstr("must be between -1000000 and 1000000"));
  }
  EXPECT_THROW(load(dir, scenario({{"robots", "\n  - {name: R1, model: generic_ugv, start: A, yaw: 100}"}})),
               ConfigError);
}

planning::RobotModel model_with_task(const ScratchDir& dir, const std::string& task) {
  const std::string text = "model: m\ncategory: ugv\natomic_tasks:\n"
                           "  goTo: {action: drive, cost_per_m: 0.4, estimate_speed: 1.0}\n"
                           "  takePicture: {action: timed, cost: 1, duration: 1}\n"
                           "tasks:\n  " + task + "\n";
  return load_robot_model(test::hostile::write_file(dir.path() / "model.yaml", text).string());
}

TEST(ModelLimits, RepeatsExpandUpToTheStepLimitAndNoFurther) {
  ScratchDir dir;
  const auto at_limit = model_with_task(dir, "shoot: [{repeat: 1000, steps: [{repeat: 10, steps: [takePicture]}]}]");
  EXPECT_EQ(at_limit.tasks.at("shoot").steps.size(), limits::max_steps);
  try {
    model_with_task(dir, "shoot: [takePicture, {repeat: 1000, steps: [{repeat: 10, steps: [takePicture]}]}]");
    FAIL() << "10001 steps were accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.entry(), "tasks.shoot[1]");
    EXPECT_THAT(e.message(), HasSubstr("the task has 10001 steps"));
  }
  EXPECT_THROW(model_with_task(dir, "shoot: [{repeat: 1001, steps: [takePicture]}]"), ConfigError);
}

TEST(ModelLimits, NumbersOutsidePhysicalRangesAreRejected) {
  ScratchDir dir;
  const std::string base = "model: m\ncategory: ugv\ntasks:\n  shoot: [takePicture]\n";
  const auto error = [&](const std::string& extra) {
    try {
      load_robot_model(test::hostile::write_file(dir.path() / "model.yaml", base + extra).string());
    } catch (const ConfigError& e) {
      return e.entry() + ": " + e.message();
    }
    return std::string{"accepted"};
  };
  EXPECT_THAT(error("atomic_tasks:\n  takePicture: {action: timed, duration: 1e300}\n"),
              HasSubstr("atomic_tasks.takePicture.duration: must be between 0 and 1000000"));
  EXPECT_THAT(error("atomic_tasks:\n  takePicture: {action: timed, cost: 1e9}\n"),
              HasSubstr("atomic_tasks.takePicture.cost: must be between 0 and 100"));
  EXPECT_THAT(error("motion: {max_speed: 1e-300}\natomic_tasks:\n  takePicture: {action: timed}\n"),
              HasSubstr("motion.max_speed: must be between 0.001 and 100"));
  EXPECT_THAT(error("atomic_tasks:\n  takePicture: {action: timed}\nmodel: again\n"),
              HasSubstr("model: duplicate key 'model', at lines 1 and 7"));
}

} // namespace
} // namespace hemuro::config

namespace hemuro::config {
namespace {

TEST(ScenarioLimits, ATenHourRunOfAThousandRobotsIsAccepted) {
  ScratchDir dir;
  std::string robots;
  for (int i = 0; i < 1000; ++i) robots += "\n  - {name: R" + std::to_string(i) + ", model: generic_ugv, start: A}";
  std::string stations;
  for (int i = 0; i < 100; ++i) stations += "\n  - {name: S" + std::to_string(i) + ", position: CS}";
  const Scenario s = load(dir, scenario({{"robots", robots}, {"stations", stations},
                                         {"missions", "\n  - {task: inspectPlace, goals: [B], deadline: 50, owner: S0}"},
                                         {"mission_rounds", "10000"}, {"run", "{max_time: 36000}"}}));
  EXPECT_EQ(s.robots.size(), 1000u);
  EXPECT_EQ(s.missions.size(), 10000u);
  EXPECT_EQ(s.auction.offer_to, 8u) << "a large fleet calls the 8 best by default";
  EXPECT_LT(total_rate(timer_load(s)), limits::max_event_rate);
}

} // namespace
} // namespace hemuro::config
