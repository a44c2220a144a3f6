// A run continued by another process, in virtual time (runtime/resume.hpp): what the earlier process
// recorded is read back (a torn last line left out, a run that ended refused), the robots start where
// the history last saw them, and the resumed run ends every mission exactly once with the invariants
// holding over the whole history.

#include "history/live_feed.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/resume.hpp"
#include "runtime/run.hpp"
#include "run_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const runtime::PreparedRun& empty_32() {
  static const auto run = runtime::prepare_run(std::string{HEMURO_SOURCE_DIR} + "/scenarios/empty_32.yaml");
  return run;
}

// empty_32 into `out`, interrupted (as by Ctrl-C) once `completions` missions have completed.
runtime::RunResult interrupted_run(const fs::path& out, std::size_t completions) {
  runtime::RunOptions o;
  o.out_dir = out;
  o.journal_sync = false;
  auto feed = std::make_shared<history::LiveFeed>();
  o.live_feed = feed;
  std::size_t done = 0;
  o.drive.between_steps = [&] {
    std::vector<history::FedEvent> events;
    feed->take(events, 1 << 16, std::chrono::milliseconds(0));
    for (const auto& e : events) done += e.event.kind == history::Kind::mission_completed;
    if (done >= completions) runtime::request_interrupt();
  };
  auto r = runtime::run_scenario(empty_32(), o);
  runtime::clear_interrupt();
  return r;
}

runtime::RunResult resume(const fs::path& out) {
  runtime::RunOptions o;
  o.out_dir = out;
  o.journal_sync = false;
  o.resume = std::make_shared<runtime::ResumePoint>(runtime::read_resume_point(out));
  return runtime::run_scenario(empty_32(), o);
}

std::string violations(const runtime::RunResult& r) {
  std::string out;
  for (const auto& v : r.summary.verdict.violations) out += v.invariant + ": " + v.detail + "\n";
  return out;
}

void whole_run_ends_each_mission_once(const runtime::RunResult& r) {
  EXPECT_EQ(r.summary.end_reason, "all_missions_done");
  EXPECT_EQ(r.summary.missions_completed, 32u);
  EXPECT_TRUE(r.summary.verdict.ok()) << violations(r);
  std::map<std::string, int> ends, runs;
  for (const auto& e : r.history) {
    if (e.kind == history::Kind::mission_completed || e.kind == history::Kind::mission_failed) ++ends[e.mission];
    if (e.kind == history::Kind::execution_ended && e.ok && !e.owner.empty()) ++runs[e.mission];
  }
  EXPECT_EQ(ends.size(), 32u);
  for (const auto& [m, n] : ends) EXPECT_EQ(n, 1) << m;
  for (const auto& [m, n] : runs) EXPECT_EQ(n, 1) << m << " ran to its end " << n << " times";
}

} // namespace

TEST(Resume, AnInterruptedVirtualRunGoesOnFromWhereItStood) {
  const fs::path out = test::scratch("resume", "interrupted");
  const auto first = interrupted_run(out, 10);
  ASSERT_EQ(first.summary.end_reason, "interrupted");
  ASSERT_LT(first.summary.missions_completed, 32u);
  EXPECT_FALSE(first.summary.open_missions.empty()) << "what was open, by name";
  const auto at = runtime::read_resume_point(out);
  EXPECT_EQ(at.how, "interrupted");
  EXPECT_NEAR(at.resume_at, at.stopped_at + 0.001, 1e-9);
  const auto r = resume(out);
  whole_run_ends_each_mission_once(r);
  ASSERT_EQ(r.summary.gaps.size(), 1u);
  EXPECT_EQ(r.summary.gaps[0].how, "interrupted");
  EXPECT_NEAR(r.summary.gaps[0].at_s, at.resume_at, 1e-9);
  for (const auto& e : r.history)
    if (e.time > at.resume_at) {
      EXPECT_NE(e.kind, history::Kind::run_started) << "one run, resumed once";
    }
  EXPECT_EQ(r.summary.restarts, first.summary.restarts) << "the resume's own downs and ups are not restarts";
  EXPECT_THAT(test::read(out / "events.log"), HasSubstr("[SYSTEM] Log resumed at: "));
}

TEST(Resume, APartialHistoryOfAProcessThatDiedIsReadUpToItsLastWholeLine) {
  const fs::path out = test::scratch("resume", "died");
  interrupted_run(out, 12);
  // What a killed process leaves: no end of run, no report of what was open, a last line half written.
  const fs::path stream = out / "journal" / "history.jsonl";
  std::vector<std::string> lines;
  {
    std::ifstream in(stream);
    for (std::string line; std::getline(in, line);)
      if (line.find("\"run_ended\"") == std::string::npos && line.find("\"mission_open\"") == std::string::npos)
        lines.push_back(line);
  }
  {
    std::ofstream o(stream, std::ios::trunc);
    for (std::size_t i = 0; i + 1 < lines.size(); ++i) o << lines[i] << '\n';
    o << lines.back().substr(0, lines.back().size() / 2);
  }
  fs::remove(out / "summary.json");
  const auto at = runtime::read_resume_point(out);
  EXPECT_EQ(at.how, "died");
  EXPECT_EQ(at.history.size(), lines.size() - 1) << "every whole line, the torn one left out";
  whole_run_ends_each_mission_once(resume(out));
}

TEST(Resume, RobotsStartWhereTheHistoryLastSawThem) {
  runtime::ResumePoint at;
  at.robots["Robo0"] = {{1.5, -2.0, 0.0}, 0.75, 42.0};
  const auto moved = runtime::resumed_run(empty_32(), at);
  for (const auto& r : moved.scenario.robots) {
    if (r.name == "Robo0") {
      EXPECT_DOUBLE_EQ(r.start.value.x, 1.5);
      EXPECT_DOUBLE_EQ(r.start.value.y, -2.0);
      EXPECT_DOUBLE_EQ(r.yaw, 0.75);
      EXPECT_DOUBLE_EQ(r.battery, 42.0);
    } else {
      EXPECT_DOUBLE_EQ(r.battery, 60.0) << "no sample: where and as the scenario starts it";
    }
  }
}

TEST(Resume, ARunThatEndedOrNeverRecordedIsRefusedByName) {
  const fs::path ended = test::scratch("resume", "ended");
  runtime::RunOptions o;
  o.out_dir = ended;
  o.journal_sync = false;
  runtime::run_scenario(empty_32(), o);
  try {
    runtime::read_resume_point(ended);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("its run has ended (all_missions_done): there is nothing to resume"));
  }
  const fs::path nothing = test::scratch("resume", "nothing");
  fs::create_directories(nothing);
  EXPECT_THROW(runtime::read_resume_point(nothing), std::runtime_error);
}
