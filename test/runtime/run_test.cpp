// Whole runs of the shipped scenarios: outcomes, output files, replay.

#include "runtime/prepared_run.hpp"
#include "history/robot_path.hpp"
#include "runtime/run.hpp"
#include "run_files.hpp"

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace hemuro;
namespace fs = std::filesystem;
using ::testing::StartsWith;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

fs::path scratch(const std::string& name) { return test::scratch("run_test", name); }
using test::read;
using test::without_first_line;

runtime::RunResult run(const std::string& scenario, const fs::path& out, std::optional<std::uint64_t> seed = {},
                       double realtime = 0.0) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/" + scenario);
  runtime::RunOptions options;
  options.out_dir = out;
  options.seed = seed;
  options.realtime = realtime;
  return runtime::run_scenario(prepared, options);
}

} // namespace

TEST(Run, EmptyWorldCompletesTheFourMissionsOfTable8) {
  const auto out = scratch("empty");
  const auto result = run("empty.yaml", out);
  const auto& s = result.summary;
  EXPECT_EQ(s.end_reason, "all_missions_done");
  EXPECT_EQ(s.missions_offered, 4u);
  EXPECT_EQ(s.missions_completed, 4u);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_EQ(s.missions_failed, 0u);
  EXPECT_GT(s.makespan_s, 10.0);
  EXPECT_LT(s.makespan_s, 200.0);
  EXPECT_GT(s.messages, 100u);

  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  for (const char* key : {"missions_offered", "missions_completed", "missions_failed", "missions_lost", "reallocations",
                          "charging_requests", "makespan_s", "wall_s", "realtime_factor", "messages", "seed", "collisions"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["missions_completed"], 4);
  EXPECT_EQ(summary["seed"], 1);

  const std::string log = read(out / "events.log");
  EXPECT_THAT(log, StartsWith("[SYSTEM] Log started at: "));
  const std::string second = without_first_line(log).substr(0, without_first_line(log).find('\n'));
  EXPECT_TRUE(std::regex_match(second, std::regex(R"(\[\d+\.\d{4} s\]\[[A-Za-z0-9/_#]+\] .+)"))) << second;

  const std::string csv = read(out / "missions.csv");
  EXPECT_THAT(csv, StartsWith("mission,task,owner,executor,offered_s,allocated_s,started_s,finished_s,deadline_s,"
                              "estimated_s,actual_s,status,auctions,reallocations,reallocation_reasons\n"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << "a header and four missions";
  std::size_t complete = 0;
  for (std::size_t at = csv.find(",Complete,"); at != std::string::npos; at = csv.find(",Complete,", at + 1)) ++complete;
  EXPECT_EQ(complete, 4u);
}

TEST(Run, MissionRowsCarryTheTimeline) {
  const auto result = run("empty.yaml", {});
  ASSERT_EQ(result.missions.size(), 4u);
  for (const auto& m : result.missions) {
    EXPECT_EQ(m.status, "Complete") << m.id;
    EXPECT_EQ(m.owner, "CStation1");
    EXPECT_GE(m.allocated, m.offered) << m.id;
    EXPECT_GE(m.started, m.allocated) << m.id;
    EXPECT_GT(m.finished, m.started) << m.id;
    EXPECT_NEAR(m.actual, m.finished - m.started, 1e-6) << m.id;
    EXPECT_GT(m.estimated, 0.0) << m.id;
    EXPECT_LE(m.actual, m.deadline) << m.id;
  }
}

TEST(Run, ThirtyTwoMissionsChargeAndRedirect) {
  const auto result = run("empty_32.yaml", {});
  const auto& s = result.summary;
  EXPECT_EQ(s.missions_offered, 32u);
  EXPECT_EQ(s.missions_completed, 32u);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_GE(s.charging_requests, 1u);
  EXPECT_GE(s.charging_completed, 1u);
  ASSERT_TRUE(s.reallocations_by_reason.count("low_battery"));
  EXPECT_GE(s.reallocations_by_reason.at("low_battery"), 1u) << "a robot going low mid-mission redirects it";
}

TEST(Run, CalibratedRobotsChargeBetweenMissionsInsteadOfRedirectingThem) {
  auto prepared = runtime::prepare_run(source + "/scenarios/empty_32.yaml");
  prepared.scenario.auction.calibrated_estimates = true;
  const auto result = runtime::run_scenario(prepared, {});
  const auto& s = result.summary;
  EXPECT_EQ(s.missions_completed, 32u);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_EQ(s.reallocations_by_reason.count("low_battery"), 0u) << "nobody runs low in the middle of a mission";
  std::size_t between = 0;
  for (const auto& e : result.history)
    between += e.kind == history::Kind::charge_requested && e.reason == "short_for_work";
  EXPECT_GE(between, 1u) << "robots charge when they decline work for their battery";
  EXPECT_GE(s.charging_completed, 1u);
}

TEST(Run, SameSeedReplaysIdenticallyAndAnotherSeedDiffers) {
  const auto a = scratch("replay_a"), b = scratch("replay_b"), c = scratch("replay_c");
  run("empty_32.yaml", a);
  run("empty_32.yaml", b);
  run("empty_32.yaml", c, 7);
  EXPECT_EQ(without_first_line(read(a / "events.log")), without_first_line(read(b / "events.log")));
  EXPECT_EQ(read(a / "missions.csv"), read(b / "missions.csv"));
  EXPECT_NE(without_first_line(read(a / "events.log")), without_first_line(read(c / "events.log")));
}

TEST(Run, RealTimeModeRunsTheSameActorsAgainstTheWallClock) {
  // 50 simulated seconds per wall second: the empty world takes about a second.
  const auto result = run("empty.yaml", {}, {}, 50.0);
  const auto& s = result.summary;
  EXPECT_EQ(s.missions_completed, 4u);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_GT(s.wall_s, s.makespan_s / 50.0 * 0.8) << "paced by the wall clock, not as fast as possible";
}

TEST(Run, HospitalOnBulletCompletesWithoutContacts) {
  const auto result = run("hospital.yaml", {});
  const auto& s = result.summary;
  EXPECT_EQ(s.backend, "bullet");
  EXPECT_EQ(s.missions_completed, 8u);
  EXPECT_EQ(s.missions_lost, 0u);
  EXPECT_EQ(s.collisions_robot_world, 0u);
  EXPECT_EQ(s.collisions_robot_robot, 0u);
  EXPECT_GE(s.charging_requests, 2u) << "thesis 5.3.2: both robots, starting at 60 %, charge at least once";
  EXPECT_EQ(s.reallocations_by_reason.count("stuck"), 0u) << "a robot parked on a goal makes way";
  EXPECT_GT(s.robots.at("Thor").distance_m, 10.0);
  EXPECT_GT(s.robots.at("Afrodite").distance_m, 10.0);

  // The history carries the paths the robots followed, around the walls, and says when each ended.
  std::size_t paths = 0, bent = 0, ended = 0;
  for (const auto& e : result.history) {
    if (e.kind != history::Kind::robot_path) continue;
    const auto points = history::path_of_detail(e.detail);
    ASSERT_TRUE(points) << e.detail;
    if (points->empty()) ++ended;
    else ++paths;
    if (points->size() > 2) ++bent;
  }
  EXPECT_GE(paths, 8u);
  EXPECT_GT(bent, paths / 2) << "most paths in the hospital turn corners";
  EXPECT_GT(ended, 0u);
}

TEST(Run, WarehouseUavFliesItsInspectionsAndTheUgvDelivers) {
  const auto result = run("warehouse.yaml", {});
  const auto& s = result.summary;
  EXPECT_EQ(s.missions_completed, 4u);
  EXPECT_EQ(s.collisions_robot_world, 0u);
  EXPECT_EQ(s.robots.at("Hermes").missions_completed, 2u) << "inspectArea is for the Clover";
  EXPECT_EQ(s.robots.at("Zeus").missions_completed, 2u);
  EXPECT_GT(s.robots.at("Hermes").airborne_s, 100.0);
  EXPECT_DOUBLE_EQ(s.robots.at("Zeus").airborne_s, 0.0);
  // Two inspections: per flight arm 1 %, takeOff 1.5 %, five pictures 5 %, land 1 %; plus 0.333 %/s airborne.
  const double expected = 100.0 - 2 * (1.0 + 1.5 + 5.0 + 1.0) - 0.333 * s.robots.at("Hermes").airborne_s;
  EXPECT_NEAR(s.robots.at("Hermes").battery_end, expected, 1.5) << "the last status report may be up to 1 s old";
}

TEST(Run, PacedVirtualTimeFollowsTheWallClockPausesAndStillReplaysExactly) {
  const auto prepared = runtime::prepare_run(source + "/scenarios/empty.yaml");
  const auto fast = runtime::run_scenario(prepared, {});
  runtime::RunOptions paced;
  paced.drive.pace = 200.0;  // 52 simulated seconds in about a quarter of a second
  int steps = 0, pauses = 0;
  paced.drive.between_steps = [&] { ++steps; };
  paced.drive.paused = [&] { return ++pauses <= 5; };  // paused for the first five looks
  const auto slow = runtime::run_scenario(prepared, paced);
  EXPECT_GT(slow.summary.wall_s, fast.summary.makespan_s / 200.0 * 0.8) << "paced by the wall clock";
  EXPECT_GT(steps, 10);
  EXPECT_EQ(slow.missions.size(), fast.missions.size());
  for (std::size_t i = 0; i < fast.missions.size(); ++i) {
    EXPECT_EQ(slow.missions[i].finished, fast.missions[i].finished) << "the pace changes when, not what";
    EXPECT_EQ(slow.missions[i].executor, fast.missions[i].executor);
  }
}
