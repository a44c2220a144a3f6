// The pure parts of `hemuro batch --slurm` (runtime/slurm.hpp) and of run records (runtime/run_record.hpp):
// the job array's script, a task's memory, what squeue, scontrol and sacct say; a record read back as
// written, and anything else read as no record.

#include "config/scenario_file.hpp"
#include "runtime/run_record.hpp"
#include "runtime/slurm.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace hemuro;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {
const std::string source = HEMURO_SOURCE_DIR;
}

TEST(SlurmScript, TaskKRunsShardKPlusOneResumingAndTheOptionsAreSbatchs) {
  runtime::SlurmJob job;
  job.name = "hemuro-thesis";
  job.shards = 16;
  job.cpus = 8;
  job.memory_mb = 384;
  job.time = "2:00:00";
  job.partition = "batch";
  job.out = "/shared/thesis";
  job.workdir = "/home/me/hemuro";
  job.command = {"/opt/hemuro/bin/hemuro", "batch", "--sweep-file", "/home/me/it's here.yaml", "--seeds", "1-100"};
  const auto s = runtime::sbatch_script(job);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line : {"#SBATCH --job-name=hemuro-thesis\n", "#SBATCH --array=0-15\n", "#SBATCH --cpus-per-task=8\n",
                           "#SBATCH --mem=384M\n", "#SBATCH --time=2:00:00\n", "#SBATCH --partition=batch\n",
                           "#SBATCH --chdir=/home/me/hemuro\n", "#SBATCH --output=/shared/thesis/slurm/%A_%a.out\n",
                           "shard=$((SLURM_ARRAY_TASK_ID + 1))/16\n"})
    EXPECT_THAT(s, HasSubstr(line));
  EXPECT_THAT(s, HasSubstr("exec \"${HEMURO:-/opt/hemuro/bin/hemuro}\" 'batch' '--sweep-file' '/home/me/it'\\''s here.yaml' "
                           "'--seeds' '1-100' --shard \"$shard\" --resume --out '/shared/thesis' --jobs 8 --quiet\n"));
  job.time.clear();
  job.partition.clear();
  EXPECT_THAT(runtime::sbatch_script(job), Not(HasSubstr("--time")));
  EXPECT_THAT(runtime::sbatch_script(job), Not(HasSubstr("--partition")));
  EXPECT_EQ(runtime::task_log("/o", "12", 3), "/o/slurm/12_3.out");
}

TEST(SlurmScript, MemoryPerTaskGrowsWithTheScenarioAndTheJobs) {
  const auto empty = config::load_scenario(source + "/scenarios/empty.yaml");
  const auto hospital = config::load_scenario(source + "/scenarios/hospital.yaml", {{"robots", "4"}, {"rounds", "4"}});
  EXPECT_EQ(runtime::task_memory_mb(empty, 1), 128u);
  EXPECT_EQ(runtime::task_memory_mb(hospital, 2), 384u);
  EXPECT_GT(runtime::task_memory_mb(hospital, 8), runtime::task_memory_mb(hospital, 2));
  EXPECT_EQ(runtime::task_memory_mb(empty, 3) % 64, 0u);
}

TEST(SlurmScript, WhatSqueueScontrolAndSacctSay) {
  const auto queued = runtime::parse_squeue("12_0 RUNNING\n12_1 PENDING\n12_[2-3] PENDING\nnonsense\n");
  ASSERT_EQ(queued.size(), 2u) << "a range of pending tasks is not one task (squeue -r lists each)";
  EXPECT_EQ(queued[1].task, 1u);
  EXPECT_EQ(queued[1].state, "PENDING");
  const auto ended = runtime::parse_scontrol(
    "JobId=15 ArrayJobId=12 ArrayTaskId=3 JobName=x UserId=root(0) JobState=COMPLETED Reason=None ExitCode=0:0 Requeue=1\n"
    "JobId=14 ArrayJobId=12 ArrayTaskId=2 JobName=x JobState=CANCELLED Reason=None ExitCode=0:15\n");
  ASSERT_EQ(ended.size(), 2u);
  EXPECT_EQ(ended[0].task, 2u);
  EXPECT_EQ(ended[0].state, "CANCELLED");
  EXPECT_EQ(ended[0].exit_code, "0:15");
  EXPECT_EQ(ended[1].state, "COMPLETED");
  const auto accounted = runtime::parse_sacct("12_0|COMPLETED|0:0\n12_2|CANCELLED by 0|0:15\n12.batch|COMPLETED|0:0\n");
  ASSERT_EQ(accounted.size(), 2u);
  EXPECT_EQ(accounted[1].state, "CANCELLED");
  EXPECT_EQ(runtime::parse_job_id("123\n"), "123");
  EXPECT_EQ(runtime::parse_job_id("124;cluster\n"), "124");
  EXPECT_FALSE(runtime::parse_job_id("sbatch: error: Batch job submission failed").has_value());
}

TEST(RunRecord, ReadBackAsWrittenAndAnythingElseIsNoRecord) {
  runtime::RunRecord r;
  r.index = 6;
  r.identity = "0123456789abcdef";
  r.folder = "runs/007_hospital_robots=4_seed=3";
  r.scenario = "hospital";
  r.settings = {{"robots", "4"}};
  r.parameters = {{"robots", "4"}, {"rounds", "1"}};
  r.seed = 3;
  r.robots = 4;
  r.end_reason = "all_missions_done";
  r.makespan_s = 490.123456789;
  r.reference_makespan_s = 613.2;
  r.reference = "thesis Table 14";
  r.missions = r.completed = 8;
  r.reallocations = 2;
  r.reallocations_by_reason = {{"low_battery", 2}};
  r.energy_used_pct = 81.25;
  r.distance_m = 123.4;
  r.idle_share = 0.31;
  r.messages = 4321;
  r.wall_s = 0.5;
  const auto back = runtime::parse_record(runtime::record_json(r));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(runtime::record_json(*back), runtime::record_json(r));
  EXPECT_EQ(back->makespan_s, r.makespan_s) << "doubles read back exactly: the merged table equals the batch's";
  EXPECT_EQ(back->parameters, r.parameters);
  const auto text = runtime::record_json(r);
  EXPECT_FALSE(runtime::parse_record(text.substr(0, text.size() / 2)).has_value()) << "a torn file";
  EXPECT_FALSE(runtime::parse_record("").has_value());
  EXPECT_FALSE(runtime::parse_record("{\"format\": 1}").has_value());
  EXPECT_FALSE(runtime::read_record("/no/such/folder").has_value());
}
