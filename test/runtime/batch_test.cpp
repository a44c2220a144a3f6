// Batches: the plan of a sweep, runs in parallel equal to single runs, table.csv.

#include "config/config_error.hpp"
#include "config/scenario_file.hpp"
#include "runtime/batch.hpp"
#include "runtime/batch_table.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "run_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include <unistd.h>

using namespace hemuro;
namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

const std::string source = HEMURO_SOURCE_DIR;
const std::string fixture = source + "/test/config/fixtures/parameters.yaml";

fs::path scratch(const std::string& name) { return test::scratch("batch_test", name); }
using test::read;
using test::without_first_line;

std::size_t column(const runtime::BatchTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << "no column " << name;
  return static_cast<std::size_t>(it - t.columns.begin());
}

} // namespace

TEST(BatchPlan, EveryCombinationOfEveryAxisForEverySeed) {
  config::Sweep sweep;
  sweep.groups = {{"a.yaml", {{"robots", {"2", "4"}}, {"rounds", {"1", "2", "4"}}}}, {"b.yaml", {}}};
  sweep.axes = {{"allocator", {"joint", "contract_net"}}};
  sweep.seeds = {1, 2};
  const auto plan = runtime::plan_batch(sweep);
  ASSERT_EQ(plan.size(), 2u * 3u * 2u * 2u + 2u * 2u);
  EXPECT_EQ(plan[0].scenario_file, "a.yaml");
  EXPECT_EQ(plan[0].settings, (config::ParameterSettings{{"robots", "2"}, {"rounds", "1"}, {"allocator", "joint"}}));
  EXPECT_EQ(plan[0].seed, 1u);
  EXPECT_EQ(plan[1].seed, 2u) << "seeds vary fastest";
  EXPECT_EQ(plan[2].settings.at("allocator"), "contract_net") << "then the last axis";
  EXPECT_EQ(plan[4].settings.at("rounds"), "2");
  EXPECT_EQ(plan[12].settings.at("robots"), "4") << "the first axis slowest";
  EXPECT_EQ(plan[24].scenario_file, "b.yaml");
  EXPECT_EQ(plan[24].settings, (config::ParameterSettings{{"allocator", "joint"}}));
}

TEST(BatchPlan, AGroupsOwnAxisReplacesTheCommonOne) {
  config::Sweep sweep;
  sweep.groups = {{"a.yaml", {{"allocator", {"joint"}}}}};
  sweep.axes = {{"allocator", {"joint", "contract_net"}}};
  const auto plan = runtime::plan_batch(sweep);
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_FALSE(plan[0].seed.has_value()) << "no seeds given: the scenario's";
}

TEST(BatchPlan, RunFoldersAreUniqueAndSortLikeThePlan) {
  EXPECT_EQ(runtime::run_folder(6, 80, "hospital", {{"robots", "4"}, {"rounds", "2"}}, 3),
            fs::path("runs/007_hospital_robots=4_rounds=2_seed=3"));
  EXPECT_EQ(runtime::run_folder(0, 1200, "a b", {{"x", "p/q"}}, 1), fs::path("runs/0001_a_b_x=p_q_seed=1"));
}

TEST(Batch, EachRunGivesExactlyWhatASingleRunGives) {
  const auto out = scratch("same");
  const config::ParameterSettings settings{{"robots", "4"}, {"rounds", "1"}};
  config::Sweep sweep;
  sweep.groups = {{source + "/scenarios/hospital.yaml", {{"allocator", {"contract_net", "joint"}}}}};
  sweep.axes = {{"robots", {"4"}}, {"rounds", {"1"}}};
  sweep.seeds = {3};
  runtime::BatchOptions options;
  options.jobs = 2;
  options.out_dir = out / "batch";
  std::mutex worlds_mutex;
  std::set<const physics::StaticWorld*> worlds;
  options.after_run = [&](const runtime::BatchRunResult& r) {
    std::lock_guard lock{worlds_mutex};
    worlds.insert(r.prepared->world.get());
  };
  const auto batch = runtime::run_batch(runtime::plan_batch(sweep), options);
  ASSERT_EQ(batch.runs.size(), 2u);
  EXPECT_EQ(batch.world_loads, 1u) << "the hospital is loaded once for both runs";
  EXPECT_EQ(worlds.size(), 1u) << "both runs on the one world";

  // The contract_net run, made while the joint one ran beside it, against `hemuro run --set allocator=contract_net`.
  const auto& r = batch.runs[0];
  auto single_settings = settings;
  single_settings["allocator"] = "contract_net";
  runtime::RunOptions single;
  single.seed = 3;
  single.out_dir = out / "single";
  const auto result = runtime::run_scenario(runtime::prepare_run(source + "/scenarios/hospital.yaml", single_settings), single);
  const fs::path folder = options.out_dir / r.folder;
  EXPECT_EQ(read(folder / "missions.csv"), read(single.out_dir / "missions.csv")) << r.folder;
  EXPECT_EQ(without_first_line(read(folder / "events.log")), without_first_line(read(single.out_dir / "events.log")));
  EXPECT_GT(without_first_line(read(folder / "events.log")).size(), 1000u);
  EXPECT_EQ(r.makespan_s, result.summary.makespan_s);
  EXPECT_EQ(r.messages, result.summary.messages);
  EXPECT_EQ(r.completed, 8u);
  EXPECT_EQ(r.robots, 4u);
  EXPECT_EQ(r.settings.at("allocator"), "contract_net");
  EXPECT_TRUE(fs::exists(folder / "summary.json"));
  EXPECT_TRUE(fs::exists(folder / "run.json"));
  EXPECT_NE(batch.runs[0].settings.at("allocator"), batch.runs[1].settings.at("allocator"));
}

TEST(Batch, TheTableHasARowPerRunAndAColumnPerParameter) {
  config::Sweep sweep;
  sweep.groups = {{fixture, {{"fleet", {"1", "2"}}}}, {source + "/scenarios/empty.yaml", {}}};
  sweep.seeds = {1, 2};
  runtime::BatchOptions options;
  options.jobs = 2;
  const auto batch = runtime::run_batch(runtime::plan_batch(sweep), options);
  const auto table = runtime::batch_table(runtime::records_of(batch.runs));
  ASSERT_EQ(table.rows.size(), 6u);
  EXPECT_THAT(std::vector<std::string>(table.columns.begin(), table.columns.begin() + 11),
              ElementsAre("run", "folder", "scenario", "fleet", "start_battery", "rounds", "emergency", "pace", "deadline",
                          "allocator", "seed"));
  for (const char* c : {"end_reason", "makespan_s", "reference_makespan_s", "reference", "missions", "completed", "failed",
                        "lost", "unfinished", "reallocations", "charging_requests", "charging_completed",
                        "collisions_robot_world", "collisions_robot_robot", "energy_used_pct", "distance_m", "wall_s",
                        "realtime_factor", "messages"})
    column(table, c);
  for (const auto& row : table.rows) ASSERT_EQ(row.size(), table.columns.size());

  const auto& first = table.rows[0];
  EXPECT_EQ(first[column(table, "run")], "1");
  EXPECT_EQ(first[column(table, "scenario")], "params_1");
  EXPECT_EQ(first[column(table, "fleet")], "1");
  EXPECT_EQ(first[column(table, "pace")], "relaxed") << "unswept parameters show their values";
  EXPECT_EQ(first[column(table, "seed")], "1");
  EXPECT_EQ(first[column(table, "reference")], "");
  EXPECT_EQ(table.rows[1][column(table, "seed")], "2");
  EXPECT_EQ(table.rows[2][column(table, "fleet")], "2");
  EXPECT_EQ(table.rows[2][column(table, "reference")], "another") << "fleet 2 matches a reference";
  EXPECT_EQ(table.rows[2][column(table, "reference_makespan_s")], "20.000");
  const auto& empty = table.rows[4];
  EXPECT_EQ(empty[column(table, "scenario")], "empty");
  EXPECT_EQ(empty[column(table, "fleet")], "") << "the empty scenario has no parameters";
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const auto& s = batch.runs[i];
    EXPECT_EQ(table.rows[i][column(table, "completed")], std::to_string(s.completed));
    EXPECT_EQ(table.rows[i][column(table, "messages")], std::to_string(s.messages));
    EXPECT_EQ(table.rows[i][column(table, "lost")], "0");
    EXPECT_EQ(table.rows[i][column(table, "end_reason")], "all_missions_done");
  }
  EXPECT_EQ(empty[column(table, "missions")], "4");

  const auto configurations = runtime::batch_configurations(runtime::records_of(batch.runs));
  ASSERT_EQ(configurations.size(), 3u);
  EXPECT_EQ(configurations[0].runs, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(configurations[1].settings.at("fleet"), "2");
  EXPECT_LE(configurations[2].makespan_min, configurations[2].makespan_median);
  EXPECT_LE(configurations[2].makespan_median, configurations[2].makespan_max);
  EXPECT_EQ(configurations[2].completed, 8u);
  EXPECT_FALSE(configurations[0].reference_makespan_s.has_value());
  ASSERT_TRUE(configurations[1].reference_makespan_s.has_value());
  EXPECT_EQ(*configurations[1].reference_makespan_s, 20.0);
  EXPECT_EQ(configurations[1].reference, "another");
}

TEST(Batch, ABadValueStopsTheBatchBeforeAnyRun) {
  config::Sweep sweep;
  sweep.groups = {{fixture, {{"fleet", {"1", "9"}}}}};
  const auto out = scratch("bad");
  runtime::BatchOptions options;
  options.out_dir = out;
  try {
    runtime::run_batch(runtime::plan_batch(sweep), options);
    ADD_FAILURE() << "fleet=9 was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("parameters.fleet: --set fleet=9: must be <= 3 (got 9)"));
  }
  EXPECT_FALSE(fs::exists(out / "runs")) << "nothing ran";
}
