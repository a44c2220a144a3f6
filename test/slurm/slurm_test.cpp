// `hemuro batch --slurm` on a real single-node Slurm (local_slurm.hpp): a sweep of 16 runs as a job
// array of 4 gives the single-process batch's table; an array task cancelled mid-shard (scancel) is
// submitted once more and redoes only that shard's unfinished runs.

#include "cli_process.hpp"
#include "local_slurm.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

using namespace hemuro;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

const std::vector<std::string> sweep = {"batch", "scenarios/hospital.yaml", "--sweep", "robots=4", "--sweep", "rounds=4",
                                        "--seeds", "1-16"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// table.csv without the figures that depend on the machine (wall_s, realtime_factor).
std::vector<std::string> table_without_wall_times(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (keep.empty())
      for (const auto& f : fields) keep.push_back(f != "wall_s" && f != "realtime_factor");
    std::string row;
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i < keep.size() && keep[i]) row += fields[i] + ",";
    rows.push_back(row);
  }
  return rows;
}

class SlurmBatch : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    slurm_ = new test::LocalSlurm;
    if (!slurm_->start(why_not_)) {
      delete slurm_;
      slurm_ = nullptr;
    }
  }
  static void TearDownTestSuite() {
    delete slurm_;  // stops the daemons by their pids
    slurm_ = nullptr;
  }
  void SetUp() override {
    if (!slurm_) GTEST_SKIP() << "no Slurm on this machine: " << why_not_;
    out_ = fs::temp_directory_path() / ("hemuro_slurm_test_" + std::to_string(getpid()));
  }

  static test::CliOptions options() {
    test::CliOptions o;
    o.address_space_mb = 0;
    o.deadline_s = 150;
    return o;
  }

  static test::LocalSlurm* slurm_;
  static std::string why_not_;
  fs::path out_;
};

test::LocalSlurm* SlurmBatch::slurm_ = nullptr;
std::string SlurmBatch::why_not_;

// Each run of a shard, its run.json's inode (a rewrite through a rename makes a new one).
std::map<std::string, ino_t> records_of_shard(const fs::path& out, std::size_t shard_index) {
  std::map<std::string, ino_t> out_records;
  std::ifstream in(out / "shards" / (std::to_string(shard_index + 1) + "-of-4") / "shard.json");
  const auto manifest = nlohmann::json::parse(in);
  for (const auto& run : manifest.at("plan"))
    if (run.at(2).get<std::size_t>() == shard_index + 1) {
      struct stat st{};
      const auto file = out / run.at(1).get<std::string>() / "run.json";
      out_records[run.at(1).get<std::string>()] = stat(file.c_str(), &st) == 0 ? st.st_ino : 0;
    }
  return out_records;
}

std::size_t complete(const std::map<std::string, ino_t>& records) {
  std::size_t n = 0;
  for (const auto& [folder, inode] : records) n += inode != 0;
  return n;
}

} // namespace

TEST_F(SlurmBatch, AJobArrayOfFourGivesTheTableOfTheSingleProcessBatch) {
  const auto single = test::run_hemuro(with(sweep, {"--jobs", "2", "--quiet", "--out", (out_ / "single").string()}), options());
  ASSERT_EQ(single.exit_code, 0) << single.out << single.err;
  const auto array = test::run_hemuro(
    with(sweep, {"--slurm", "--shards", "4", "--wait", "--time", "5", "--out", (out_ / "array").string()}), options());
  ASSERT_EQ(array.exit_code, 0) << array.out << array.err;
  EXPECT_THAT(array.out, HasSubstr("in a job array of 4 tasks"));
  EXPECT_THAT(array.out, HasSubstr("Merged 4 shard(s) of one sweep"));
  EXPECT_THAT(array.out, HasSubstr("Batch: 16 runs, 1 configurations"));
  const auto script = read(out_ / "array" / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-3"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=5"));
  EXPECT_THAT(script, HasSubstr("--shard \"$shard\" --resume"));
  for (int task = 0; task < 4; ++task)
    EXPECT_TRUE(fs::exists(out_ / "array" / "shards" / (std::to_string(task + 1) + "-of-4") / "table.csv"));
  const auto expected = table_without_wall_times(out_ / "single" / "table.csv");
  ASSERT_EQ(expected.size(), 17u);
  EXPECT_EQ(table_without_wall_times(out_ / "array" / "table.csv"), expected);
  fs::remove_all(out_);
}

TEST_F(SlurmBatch, ACancelledTaskIsSubmittedOnceMoreAndRedoesOnlyItsShardsUnfinishedRuns) {
  const fs::path out = out_ / "cancel";
  fs::create_directories(out_);
  const fs::path log = out_ / "cancel.txt";
  // hemuro batch --slurm --wait in the background, its output in a file.
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    if (chdir(HEMURO_SOURCE_DIR) != 0) _exit(125);
    auto args = with(sweep, {"--slurm", "--shards", "4", "--wait", "--out", out.string()});
    std::vector<char*> argv{const_cast<char*>(HEMURO_CLI)};
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(HEMURO_CLI, argv.data());
    _exit(126);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(150);
  auto before_deadline = [&] { return std::chrono::steady_clock::now() < deadline; };
  // Task 2 (shard 3/4) has made some of its runs, not all: cancel it.
  std::string job;
  std::map<std::string, ino_t> records;
  while (before_deadline()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (job.empty()) {
      std::ifstream jobs(out / "slurm" / "jobs");
      std::getline(jobs, job);
      continue;
    }
    if (!fs::exists(out / "shards" / "3-of-4" / "shard.json")) continue;
    records = records_of_shard(out, 2);
    if (complete(records) > 0) break;
  }
  ASSERT_FALSE(job.empty()) << read(log);
  ASSERT_GT(complete(records), 0u) << read(log);
  ASSERT_LT(complete(records), records.size()) << "the shard had finished before it could be cancelled";
  test::run_program({"scancel", job + "_2"});
  // Once the task has left the queue, what it finished is what it leaves.
  for (int code = 0; before_deadline();) {
    const auto queued = test::run_program({"squeue", "-h", "-r", "-j", job + "_2", "-o", "%T"}, &code);
    if (code != 0 || queued.find_first_not_of(" \n") == std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto kept = records_of_shard(out, 2);

  int status = 0;
  while (before_deadline() && waitpid(pid, &status, WNOHANG) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!before_deadline()) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    FAIL() << "hemuro batch --slurm --wait did not end in time:\n" << read(log);
  }
  const auto output = read(log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_THAT(output, HasSubstr("task 2 (shard 3/4) ended CANCELLED"));
  EXPECT_THAT(output, HasSubstr(": tasks 2 again, resuming their shards")) << "only the cancelled task again";
  EXPECT_THAT(output, HasSubstr("Merged 4 shard(s) of one sweep"));
  // The second attempt of task 2 kept every run the first had finished and made the others.
  std::string second_job;
  {
    std::ifstream jobs(out / "slurm" / "jobs");
    std::getline(jobs, second_job);
    std::getline(jobs, second_job);
  }
  const auto again = read(out / "slurm" / (second_job + "_2.out"));
  const std::size_t finished = complete(kept), left = kept.size() - finished;
  EXPECT_THAT(again, HasSubstr("Shard 3/4: 4 of the sweep's 16 runs (" + std::to_string(left) + " made, " +
                               std::to_string(finished) + " complete already)"));
  const auto after = records_of_shard(out, 2);
  for (const auto& [folder, inode] : kept) {
    ASSERT_NE(after.at(folder), 0u) << folder << " has its result after the second attempt";
    if (inode != 0) EXPECT_EQ(after.at(folder), inode) << folder << " was kept, not made again";
    else EXPECT_NE(after.at(folder), 0u);
  }
  EXPECT_FALSE(fs::exists(out / "slurm" / (second_job + "_0.out"))) << "the other tasks were not submitted again";
  fs::remove_all(out_);
}
