// Sweeps beyond one process, through the binary: a run made in a shard is the run made alone; shards
// in folders of their own merge into the whole batch's table; --merge refuses shards of different
// sweeps and names what is missing or doubled; a batch killed mid-run resumes with only its
// unfinished runs; a compare's shards merge into its comparison.

#include "cli_process.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

using namespace hemuro;
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

fs::path scratch(const std::string& name) {
  auto p = fs::temp_directory_path() / ("hemuro_batch_shards_" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string without_first_line(const std::string& text) { return text.substr(text.find('\n') + 1); }

test::CliRun hemuro_cli(std::vector<std::string> args) {
  test::CliOptions options;
  options.deadline_s = 120;
  return test::run_hemuro(args, options);
}

// table.csv's rows as column -> value, without the wall times (and without the folder where asked).
std::vector<std::map<std::string, std::string>> table(const fs::path& file, bool with_folder = true) {
  std::ifstream in(file);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
      if (header[i] != "wall_s" && header[i] != "realtime_factor" && (with_folder || header[i] != "folder"))
        row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json summary_without_wall_times(const fs::path& folder) {
  auto j = nlohmann::json::parse(read(folder / "summary.json"));
  j.erase("wall_s");
  j.erase("realtime_factor");
  return j;
}

const std::vector<std::string> empty_sweep = {"batch", "scenarios/empty.yaml", "--jobs", "2", "--quiet"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

ino_t inode(const fs::path& file) {
  struct stat st{};
  return stat(file.c_str(), &st) == 0 ? st.st_ino : 0;
}

} // namespace

TEST(BatchShards, ARunMadeInAShardIsTheRunMadeAlone) {
  const auto dir = scratch("same");
  const auto sharded = hemuro_cli({"batch", "scenarios/hospital.yaml", "--sweep", "robots=2", "--sweep", "allocator=contract_net,joint",
                               "--seeds", "1-3", "--jobs", "2", "--quiet", "--shard", "2/3", "--out", (dir / "batch").string()});
  ASSERT_EQ(sharded.exit_code, 0) << sharded.out << sharded.err;
  EXPECT_THAT(sharded.out, HasSubstr("Shard 2/3: 2 of the sweep's 6 runs (2 made, 0 complete already)"));
  const auto manifest = nlohmann::json::parse(read(dir / "batch" / "shards" / "2-of-3" / "shard.json"));
  std::string folder;
  for (const auto& run : manifest.at("plan"))
    if (run.at(2) == 2 && folder.empty()) folder = run.at(1);
  ASSERT_FALSE(folder.empty());
  EXPECT_FALSE(fs::exists(dir / "batch" / manifest.at("plan").at(0).at(1).get<std::string>()) &&
               manifest.at("plan").at(0).at(2) != 2)
    << "a run of another shard is not made";
  const auto record = nlohmann::json::parse(read(dir / "batch" / folder / "run.json"));
  const auto alone = hemuro_cli({"run", "scenarios/hospital.yaml", "--set", "robots=2", "--set",
                             "allocator=" + record.at("settings").at("allocator").get<std::string>(), "--seed",
                             std::to_string(record.at("seed").get<std::uint64_t>()), "--quiet", "--out",
                             (dir / "alone").string()});
  ASSERT_EQ(alone.exit_code, 0) << alone.out << alone.err;
  const fs::path made = dir / "batch" / folder;
  const auto events = without_first_line(read(made / "events.log"));
  EXPECT_GT(events.size(), 1000u);
  EXPECT_EQ(events, without_first_line(read(dir / "alone" / "events.log"))) << folder;
  EXPECT_EQ(read(made / "missions.csv"), read(dir / "alone" / "missions.csv"));
  EXPECT_EQ(summary_without_wall_times(made), summary_without_wall_times(dir / "alone"));
}

TEST(BatchShards, ShardsInFoldersOfTheirOwnMergeIntoTheWholeBatch) {
  const auto dir = scratch("merge");
  ASSERT_EQ(hemuro_cli(with(empty_sweep, {"--seeds", "1-9", "--out", (dir / "single").string()})).exit_code, 0);
  for (const char* shard : {"1/3", "2/3", "3/3"}) {
    const std::string node = std::string{"node"} + shard[0];
    const auto r = hemuro_cli(with(empty_sweep, {"--seeds", "1-9", "--shard", shard, "--out", (dir / node).string()}));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_FALSE(fs::exists(dir / node / "table.csv")) << "a shard writes its own table only";
    EXPECT_TRUE(fs::exists(dir / node / "shards" / (std::string{shard[0]} + "-of-3") / "table.csv"));
  }
  const auto merged = hemuro_cli({"batch", "--merge", (dir / "out").string(), (dir / "node1").string(),
                              (dir / "node2").string(), (dir / "node3").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  EXPECT_THAT(merged.out, HasSubstr("Merged 3 shard(s) of one sweep"));
  EXPECT_THAT(merged.out, HasSubstr("Batch: 9 runs, 1 configurations"));
  EXPECT_EQ(table(dir / "out" / "table.csv", false), table(dir / "single" / "table.csv", false));
  // The folders are where the runs are, from the merged batch's folder; the report's links lead there.
  const auto rows = table(dir / "out" / "table.csv");
  ASSERT_EQ(rows.size(), 9u);
  for (const auto& row : rows) {
    EXPECT_THAT(row.at("folder"), HasSubstr("../node")) << row.at("folder");
    EXPECT_TRUE(fs::exists(dir / "out" / row.at("folder") / "report.html")) << row.at("folder");
  }
  const auto runs = read(dir / "out" / "runs.html");
  EXPECT_THAT(runs, HasSubstr("href=\"" + rows[0].at("folder") + "/report.html\""));
  EXPECT_TRUE(fs::exists(dir / "out" / "report.html"));
}

TEST(BatchShards, MergeRefusesShardsOfDifferentSweeps) {
  const auto dir = scratch("different");
  ASSERT_EQ(hemuro_cli(with(empty_sweep, {"--seeds", "1-4", "--shard", "1/2", "--out", (dir / "a").string()})).exit_code, 0);
  ASSERT_EQ(hemuro_cli(with(empty_sweep, {"--seeds", "1-5", "--shard", "2/2", "--out", (dir / "b").string()})).exit_code, 0);
  const auto merged = hemuro_cli({"batch", "--merge", (dir / "out").string(), (dir / "a").string(), (dir / "b").string()});
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.err, HasSubstr("are shards of different sweeps (sweep digests"));
  EXPECT_THAT(merged.err, HasSubstr("(shard 2/2) and "));
  EXPECT_FALSE(fs::exists(dir / "out" / "table.csv"));
}

TEST(BatchShards, MergeNamesEveryRunThatIsMissingOrDoubled) {
  const auto dir = scratch("missing");
  const auto out = dir / "batch";
  for (const char* shard : {"1/2", "2/2"})
    ASSERT_EQ(hemuro_cli(with(empty_sweep, {"--seeds", "1-6", "--shard", shard, "--out", out.string()})).exit_code, 0);
  const auto manifest = nlohmann::json::parse(read(out / "shards" / "2-of-2" / "shard.json"));
  std::size_t run = 0;
  std::string folder;
  for (std::size_t i = 0; i < manifest.at("plan").size() && folder.empty(); ++i)
    if (manifest.at("plan").at(i).at(2) == 2) run = i + 1, folder = manifest.at("plan").at(i).at(1);
  fs::remove(out / folder / "run.json");
  auto merged = hemuro_cli({"batch", "--merge", out.string()});
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.err, HasSubstr("cannot merge: of 6 runs, 1 missing and 0 doubled"));
  EXPECT_THAT(merged.err, HasSubstr("run " + std::to_string(run) + " (" + folder + "): missing; shard 2/2 in " +
                                    out.string() + " has no complete result for it (no run.json: the run did not finish)"));
  EXPECT_FALSE(fs::exists(out / "table.csv"));

  // A shard not given: its runs are named with the shard that holds them.
  merged = hemuro_cli({"batch", "--merge", (dir / "only1").string(), (out / "shards" / "1-of-2").string()});
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.err, HasSubstr(folder + "): missing; no shard given holds it (it is in shard 2/2)"));

  // The same shard twice, from two folders: its runs are doubled.
  fs::copy(out, dir / "copy", fs::copy_options::recursive);
  merged = hemuro_cli({"batch", "--merge", (dir / "out").string(), out.string(), (dir / "copy").string()});
  EXPECT_EQ(merged.exit_code, 1);
  EXPECT_THAT(merged.err, HasSubstr("doubled; in " + (out / "shards" / "1-of-2").string() + " and " +
                                    (dir / "copy" / "shards" / "1-of-2").string()));

  // Made again with --resume, the shard is whole: only that run is made.
  const auto resumed = hemuro_cli(with(empty_sweep, {"--seeds", "1-6", "--shard", "2/2", "--resume", "--out", out.string()}));
  EXPECT_THAT(resumed.out, HasSubstr("(1 made, 2 complete already)"));
  merged = hemuro_cli({"batch", "--merge", out.string()});
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(table(out / "table.csv").size(), 6u);
}

// SIGKILL mid-batch: the runs that had ended keep their folders; --resume makes only the others.
TEST(BatchShards, AKilledBatchResumesWithOnlyTheRunsItHadNotFinished) {
  const auto dir = scratch("killed");
  const auto out = dir / "batch";
  const std::vector<std::string> args = {"batch", "scenarios/hospital.yaml", "--sweep", "robots=4", "--sweep", "rounds=4",
                                         "--seeds", "1-6", "--jobs", "1", "--quiet", "--out", out.string()};
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    if (chdir(HEMURO_SOURCE_DIR) != 0) _exit(125);
    std::vector<char*> argv{const_cast<char*>(HEMURO_CLI)};
    auto copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(HEMURO_CLI, argv.data());
    _exit(126);
  }
  auto complete = [&] {
    std::map<std::string, ino_t> found;
    if (fs::is_directory(out / "runs"))
      for (const auto& entry : fs::directory_iterator(out / "runs"))
        if (const auto i = inode(entry.path() / "run.json")) found[entry.path().filename().string()] = i;
    return found;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (complete().size() < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const auto kept = complete();
  ASSERT_GE(kept.size(), 2u);
  ASSERT_LT(kept.size(), 6u) << "the batch had ended before it was killed";
  EXPECT_FALSE(fs::exists(out / "table.csv"));

  auto again = args;
  again.push_back("--resume");
  const auto resumed = hemuro_cli(again);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("resumed         " + std::to_string(kept.size()) + " runs complete already, " +
                                     std::to_string(6 - kept.size()) + " made"));
  const auto after = complete();
  EXPECT_EQ(after.size(), 6u);
  for (const auto& [folder, i] : kept) EXPECT_EQ(after.at(folder), i) << folder << " was kept, not made again";
  EXPECT_EQ(table(out / "table.csv").size(), 6u);
}

TEST(BatchShards, ACompareInShardsMergesIntoItsComparison) {
  const auto dir = scratch("compare");
  const std::vector<std::string> compare = {"compare", "scenarios/hospital.yaml", "--set", "robots=2", "--set", "rounds=1",
                                            "--allocators", "contract_net,joint", "--seeds", "1-2", "--jobs", "2"};
  const auto single = hemuro_cli(with(compare, {"--out", (dir / "single").string()}));
  ASSERT_EQ(single.exit_code, 0) << single.out << single.err;
  EXPECT_THAT(single.out, HasSubstr("Solving the exact baseline: the MILP of 2 robots x 8 missions, for at most 20 s"));
  for (const char* shard : {"1/2", "2/2"}) {
    const auto r = hemuro_cli(with(compare, {"--shard", shard, "--out", (dir / "sharded").string()}));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    if (shard[0] == '2') EXPECT_THAT(r.out, Not(HasSubstr("Solving the exact baseline"))) << "the first shard solves it";
  }
  const auto merged = hemuro_cli({"batch", "--merge", (dir / "sharded").string()});
  ASSERT_EQ(merged.exit_code, 0) << merged.out << merged.err;
  EXPECT_THAT(merged.out, HasSubstr("Exact baseline (MILP, 2 robots x 8 missions"));
  EXPECT_EQ(read(dir / "sharded" / "compare.md"), read(dir / "single" / "compare.md"));
  EXPECT_THAT(read(dir / "sharded" / "report.html"), HasSubstr("<table class=\"compare\">"));
  EXPECT_EQ(table(dir / "sharded" / "table.csv"), table(dir / "single" / "table.csv"));
}
