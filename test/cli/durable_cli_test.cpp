// Runs that outlive their process, through the binary: a `run --realtime` killed (SIGKILL, by pid) and
// resumed accounts for the whole run, every mission ending exactly once across both processes; a
// second run into the same folder is refused without --force; Ctrl-C (SIGINT, by pid) mid-run leaves
// a complete set of outputs (end_reason interrupted, exit 130), and so do batch, compare and chaos for
// what ran to its end; a full disk (a small tmpfs, where this test may mount one) ends the run with
// exit 1 naming the file and "No space left on device", no output left truncated under its name; and
// the campaign's counts and exit codes.

#include "cli_process.hpp"
#include "history/jsonl.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hemuro_durable_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A hemuro process this test starts, signals and reaps by its pid (its output in a file).
class Hemuro {
public:
  Hemuro(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      if (chdir(HEMURO_SOURCE_DIR) != 0) _exit(125);
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) dup2(fd, STDOUT_FILENO), dup2(fd, STDERR_FILENO);
      std::vector<std::string> copy = args;
      std::string program = HEMURO_CLI;
      std::vector<char*> argv{program.data()};
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(126);
    }
  }
  ~Hemuro() {
    if (!reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int sig) const { kill(pid_, sig); }
  // Its exit code once it exits within `seconds` (128 + the signal that ended it); -1 if it does not.
  int wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }
  std::string output() const { return text_of(log_); }

private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  fs::path log_;
};

bool eventually(double seconds, const std::function<bool()>& done) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Missions the run's history (as it is written, journal/history.jsonl) holds completed.
std::size_t completed_in(const fs::path& out) {
  std::ifstream in(out / "journal" / "history.jsonl");
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.find("\"mission_completed\"") != std::string::npos;
  return n;
}

history::History history_of(const fs::path& out) { return history::read_jsonl(out / "history.jsonl"); }

nlohmann::json summary_of(const fs::path& out) { return nlohmann::json::parse(text_of(out / "summary.json")); }

// Every mission booked ended exactly once, completed, by one execution that ran to its end.
void every_mission_ended_once(const history::History& h, std::size_t missions) {
  std::map<std::string, int> ends, completions;
  for (const auto& e : h) {
    if (e.kind == history::Kind::mission_completed || e.kind == history::Kind::mission_failed ||
        e.kind == history::Kind::mission_cancelled)
      ++ends[e.mission];
    if (e.kind == history::Kind::execution_ended && e.ok && !e.owner.empty()) ++completions[e.mission];
  }
  EXPECT_EQ(ends.size(), missions);
  for (const auto& [m, n] : ends) EXPECT_EQ(n, 1) << m << " ended " << n << " times";
  for (const auto& [m, n] : completions) EXPECT_EQ(n, 1) << m << " ran to its end " << n << " times";
}

// What `run` leaves: every output, none partial.
void complete_outputs(const fs::path& out) {
  for (const char* f : {"events.log", "missions.csv", "summary.json", "history.jsonl", "report.html", "scene.json", "run.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".partial") << e.path() << " is left partial";
  EXPECT_THAT(text_of(out / "report.html"), HasSubstr("</html>"));
}

std::size_t lines_of(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

} // namespace

TEST(Resume, ARealtimeRunKilledMidRunIsResumedAndAccountsForTheWholeRun) {
  const fs::path out = scratch("killed");
  Hemuro first({"run", "scenarios/empty_32.yaml", "--realtime=50", "--quiet", "--out", out.string()}, out.string() + ".log");
  ASSERT_TRUE(eventually(30, [&] { return completed_in(out) >= 8; })) << first.output();
  first.signal(SIGKILL);
  ASSERT_EQ(first.wait(10), 128 + SIGKILL);
  const std::size_t before = completed_in(out);
  ASSERT_LT(before, 32u) << "killed mid-run";
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  // A second run into the folder would destroy what survived: refused.
  const auto refused = test::run_hemuro({"run", "scenarios/empty_32.yaml", "--quiet", "--out", out.string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_THAT(refused.err, HasSubstr("holds a run already"));
  EXPECT_THAT(refused.err, HasSubstr("--force"));
  EXPECT_THAT(refused.err, HasSubstr("--resume"));

  test::CliOptions long_enough;
  long_enough.deadline_s = 60;
  const auto resumed = test::run_hemuro({"run", "--resume", out.string(), "--quiet"}, long_enough);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_THAT(resumed.out, HasSubstr("Resuming the run in"));
  complete_outputs(out);
  const auto s = summary_of(out);
  EXPECT_EQ(s["resumed"], true);
  ASSERT_EQ(s["gaps"].size(), 1u);
  EXPECT_EQ(s["gaps"][0]["earlier_process"], "died");
  EXPECT_EQ(s["missions_completed"], 32);
  EXPECT_EQ(s["end_reason"], "all_missions_done");
  EXPECT_EQ(s["verdict"]["ok"], true) << s["verdict"].dump();
  every_mission_ended_once(history_of(out), 32);
  EXPECT_EQ(lines_of(text_of(out / "missions.csv")), 33u) << "one row per mission of the whole run";
  std::size_t completed_before = 0;
  for (const auto& e : history_of(out))
    completed_before += e.kind == history::Kind::mission_completed && e.time < s["gaps"][0]["at_s"].get<double>();
  EXPECT_GE(completed_before, before) << "the first process's completions are in the resumed outputs";
}

TEST(Resume, ASecondRunIntoTheSameFolderIsRefusedWithoutForce) {
  const fs::path out = scratch("twice");
  ASSERT_EQ(test::run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--out", out.string()}).exit_code, 0);
  const auto again = test::run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--out", out.string()});
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_THAT(again.err, HasSubstr(out.string() + " holds a run already"));
  EXPECT_TRUE(fs::exists(out / "journal")) << "nothing was deleted";
  const auto forced = test::run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--force", "--out", out.string()});
  EXPECT_EQ(forced.exit_code, 0);
  EXPECT_THAT(forced.err, HasSubstr("--force: replacing the run in"));
  const auto ended = test::run_hemuro({"run", "--resume", out.string()});
  EXPECT_EQ(ended.exit_code, 1);
  EXPECT_THAT(ended.err, HasSubstr("its run has ended (all_missions_done): there is nothing to resume"));
  const auto mixed = test::run_hemuro({"run", "--resume", out.string(), "--seed", "4"});
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_THAT(mixed.err, HasSubstr("--resume continues the run as it was started"));
}

TEST(Interrupt, CtrlCMidRunLeavesACompleteSetOfOutputsAndTheRunCanBeResumed) {
  const fs::path out = scratch("interrupted");
  Hemuro run({"run", "scenarios/empty_32.yaml", "--realtime=50", "--quiet", "--out", out.string()}, out.string() + ".log");
  ASSERT_TRUE(eventually(30, [&] { return completed_in(out) >= 4; })) << run.output();
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(30), 130) << run.output();
  EXPECT_THAT(run.output(), HasSubstr("interrupted"));
  complete_outputs(out);
  const auto s = summary_of(out);
  EXPECT_EQ(s["end_reason"], "interrupted");
  EXPECT_GT(s["missions_unfinished"].get<int>(), 0);
  EXPECT_EQ(s["open_missions"].size(), s["missions_unfinished"].get<std::size_t>()) << "what was open, by name";
  EXPECT_EQ(lines_of(text_of(out / "missions.csv")), 33u);
  const auto h = history_of(out);
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.back().kind, history::Kind::run_ended);
  EXPECT_EQ(h.back().reason, "interrupted");

  const auto resumed = test::run_hemuro({"run", "--resume", out.string(), "--quiet"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  const auto after = summary_of(out);
  EXPECT_EQ(after["gaps"][0]["earlier_process"], "interrupted");
  EXPECT_EQ(after["missions_completed"], 32);
  EXPECT_EQ(after["verdict"]["ok"], true) << after["verdict"].dump();
  every_mission_ended_once(history_of(out), 32);
}

TEST(Interrupt, ASecondCtrlCQuitsAtOnce) {
  const fs::path out = scratch("twice_interrupted");
  Hemuro run({"run", "scenarios/empty_32.yaml", "--realtime=20", "--quiet", "--out", out.string()}, out.string() + ".log");
  ASSERT_TRUE(eventually(30, [&] { return completed_in(out) >= 1; }));
  run.signal(SIGINT);
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(30), 130);
}

TEST(Interrupt, ABatchACompareAndACampaignKeepWhatRanToItsEnd) {
  struct Case {
    std::string name;
    std::vector<std::string> args;
  };
  const fs::path dir = scratch("interrupted_batches");
  fs::create_directories(dir);
  for (const Case& c : std::vector<Case>{
         {"batch", {"batch", "scenarios/empty.yaml", "--seeds", "1-400", "--jobs", "1", "--quiet", "--out", (dir / "batch").string()}},
         {"compare", {"compare", "scenarios/hospital.yaml", "--seeds", "1-100", "--jobs", "1", "--out", (dir / "compare").string()}},
         {"chaos", {"chaos", "scenarios/empty.yaml", "--runs", "100000", "--jobs", "1", "--out", (dir / "chaos").string()}}}) {
    Hemuro h(c.args, dir / (c.name + ".log"));
    if (c.name == "chaos") {  // it says nothing until its end: give it time for some runs
      std::this_thread::sleep_for(std::chrono::seconds(2));
    } else {
      ASSERT_TRUE(eventually(90, [&] {
        std::error_code ec;
        return std::distance(fs::directory_iterator(dir / c.name / "runs", ec), fs::directory_iterator{}) >= 3;
      })) << c.name;
    }
    h.signal(SIGINT);
    EXPECT_EQ(h.wait(60), 130) << c.name << ": " << h.output();
    if (c.name == "chaos") {
      EXPECT_THAT(h.output(), HasSubstr("interrupted: the runs that ran to their end are counted"));
      EXPECT_THAT(h.output(), HasSubstr("\nviolations 0\n"));
    } else {
      const std::string table = text_of(dir / c.name / "table.csv");
      EXPECT_GE(lines_of(table), 3u) << c.name << ": the runs that ended are in the table";
      EXPECT_LT(lines_of(table), 200u) << "interrupted before its end";
      EXPECT_THAT(table, ::testing::Not(HasSubstr(",interrupted,")));
    }
  }
}

TEST(CheckedWrites, AFullDiskEndsTheRunNamingTheFileAndLeavesNothingTruncated) {
  const fs::path disk = scratch("tmpfs");
  fs::create_directories(disk);
  if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  if (mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=256k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "; a container or chroot without CAP_SYS_ADMIN)";
  struct Unmount {
    fs::path at;
    ~Unmount() { umount2(at.c_str(), MNT_DETACH); }
  } unmount{disk};
  const fs::path out = disk / "out";
  const auto r = test::run_hemuro({"run", "scenarios/hospital.yaml", "--quiet", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("No space left on device"));
  EXPECT_THAT(r.err, HasSubstr(out.string() + "/"));
  // Whatever is there under its own name is whole.
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    const std::string text = text_of(e.path());
    const auto parses = [&text] { return !nlohmann::json::parse(text).is_discarded(); };
    if (name == "summary.json" || name == "scene.json" || name == "run.json") {
      EXPECT_NO_THROW(EXPECT_TRUE(parses())) << name << " is truncated";
    } else if (name == "history.jsonl") {
      EXPECT_NO_THROW((void)history::read_jsonl(e.path())) << name << " is truncated";
    } else if (name == "missions.csv") {
      EXPECT_EQ(lines_of(text), 9u) << name << " is truncated";
    } else if (name == "report.html") {
      EXPECT_THAT(text, HasSubstr("</html>")) << name << " is truncated";
    } else if (e.path().extension() == ".svg") {
      EXPECT_THAT(text, HasSubstr("</svg>")) << name << " is truncated";
    } else if (name == "events.log") {
      EXPECT_THAT(text, HasSubstr("[SYSTEM] Log started at:")) << name;
    }
  }
}

TEST(Campaign, ChaosCountsEveryMissionAndTheFailedShareIsAViolationOverItsThreshold) {
  const fs::path dir = scratch("campaign");
  const auto clean = test::run_hemuro({"chaos", "scenarios/empty.yaml", "--runs", "3", "--jobs", "1", "--out", (dir / "a").string()});
  EXPECT_EQ(clean.exit_code, 0) << clean.out << clean.err;
  EXPECT_THAT(clean.out, HasSubstr("\nmissions 12 completed "));
  EXPECT_THAT(clean.out, HasSubstr(" lost 0 unfinished 0 cancelled 0\n"));
  EXPECT_THAT(clean.out, HasSubstr("\nfailed_share "));
  // Every mission expires a second after its offer: all of them fail, by their absolute deadline.
  const std::vector<std::string> failing{"chaos", "scenarios/empty.yaml", "--runs", "2", "--jobs", "1", "--expires-after", "1",
                                         "--out", (dir / "b").string()};
  const auto over = test::run_hemuro(failing);
  EXPECT_EQ(over.exit_code, 3) << over.out << over.err;
  EXPECT_THAT(over.out, HasSubstr("failed 8 lost 0"));
  EXPECT_THAT(over.out, HasSubstr("\nfailed_by_reason absolute_deadline 8\n"));
  EXPECT_THAT(over.out, HasSubstr("failed_share 1.0000 (at most 0.1: --max-failed-share): VIOLATED"));
  EXPECT_THAT(over.out, HasSubstr("\nviolations_by_invariant failed_share 1\n"));
  auto tolerant = failing;
  tolerant.insert(tolerant.end(), {"--max-failed-share", "1"});
  EXPECT_EQ(test::run_hemuro(tolerant).exit_code, 0);
}

TEST(Campaign, MissionsLeftOpenByTheTimeLimitExitTwo) {
  const fs::path dir = scratch("ranked");
  const auto r = test::run_hemuro({"run", "test/cli/fixtures/open_at_max_time.yaml", "--quiet", "--out", dir.string()});
  EXPECT_THAT(r.out, HasSubstr("unfinished (max_time)"));
  EXPECT_THAT(r.out, HasSubstr("terminated at"));
  EXPECT_EQ(r.exit_code, 2) << "only `terminated`, which says what 2 says";
}
