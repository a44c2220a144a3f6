// Issue 9, as a user meets it: every hostile file gives exit 1 and a message naming the file, the line
// and the entry, within 1 GB of address space; the command line's usage errors exit 1 and say what
// is wrong; --help lists the exit codes; the progress bar shows at once and --quiet draws none; a
// run's default outputs stay inside out/.

#include "cli_process.hpp"
#include "test/config/hostile_inputs.hpp"
#include "test/physics/asset_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace hemuro::test {
namespace {

namespace fs = std::filesystem;
using physics::test::ScratchDir;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// Exited by itself with `code`: no signal (a crash, or the address-space limit), no hang.
void expect_exit(const CliRun& run, int code) {
  EXPECT_FALSE(run.timed_out) << "it hung:\n" << run.out << run.err;
  EXPECT_EQ(run.signal, 0) << "it died of signal " << run.signal << ":\n" << run.err;
  EXPECT_EQ(run.exit_code, code) << run.out << run.err;
}

class HostileFileCli : public ::testing::TestWithParam<hostile::Case> {};

TEST_P(HostileFileCli, CheckAndRunExitOneNamingFileLineAndEntry) {
  const auto& c = GetParam();
  ScratchDir dir;
  const auto written = c.write(dir.path());
  std::string where = written.error_file.lexically_normal().string();
  if (written.line > 0) where += ":" + std::to_string(written.line);
  where += ": " + (c.entry.empty() ? std::string{} : c.entry + ": ");
  // `run` reads files through the same loader as `check`; it is run too where it would have written
  // outputs (the names) or spun (the counts and periods).
  const bool also_run = c.name.rfind("name_", 0) == 0 || c.name == "missions_40000" || c.name == "timer_events";
  for (const std::string command : {"check", "run"}) {
    if (command == "run" && !also_run) continue;
    std::vector<std::string> args = {command, written.scenario.string()};
    if (command == "run") args.insert(args.end(), {"--quiet", "--out", (dir.path() / "out").string()});
    const CliRun run = run_hemuro(args);
    expect_exit(run, 1);
    EXPECT_THAT(run.err, AllOf(HasSubstr("hemuro: error: " + where), HasSubstr(c.message))) << command;
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << command << " wrote outputs";
  }
}

INSTANTIATE_TEST_SUITE_P(Issue9, HostileFileCli, ::testing::ValuesIn(hostile::cases()),
                         [](const auto& info) { return info.param.name; });

TEST(CommandLine, UsageErrorsExitOne) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
         {}, {"frobnicate"}, {"run"}, {"check"}, {"run", "scenarios/empty.yaml", "--no-such-option"},
         {"check", "a.yaml", "b.yaml"}}) {
    const CliRun run = run_hemuro(args);
    expect_exit(run, 1);
    EXPECT_THAT(run.err, HasSubstr("Run with --help for more information"));
  }
}

TEST(CommandLine, HelpListsTheExitCodes) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"--help"}, {"run", "--help"}}) {
    const CliRun run = run_hemuro(args);
    expect_exit(run, 0);
    EXPECT_THAT(run.out, AllOf(HasSubstr("Exit codes:"), HasSubstr("  0  success"), HasSubstr("  1  an error"),
                               HasSubstr("  2  run, batch"), HasSubstr("  3  run: an invariant")));
  }
}

TEST(CommandLine, SeedsAreWholeUnsignedNumbers) {
  for (const char* bad : {"-1", "18446744073709551616", "1.5", "12abc", ""}) {
    const CliRun run = run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--seed", bad});
    expect_exit(run, 1);
    EXPECT_THAT(run.err, HasSubstr(std::string{"--seed: expected an integer from 0 to 18446744073709551615, got '"} + bad +
                                   "'"));
  }
  ScratchDir dir;
  const CliRun run = run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--seed", "18446744073709551615", "--out",
                                 (dir.path() / "out").string()});
  expect_exit(run, 0);
  EXPECT_THAT(run.out, HasSubstr("seed 18446744073709551615"));
}

TEST(CommandLine, RealtimeFactorsAreFiniteAndWithinWhatTheWorldKeepsUpWith) {
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"abc", "--realtime: expected a factor (simulated seconds per wall second), got 'abc'"},
    {"2x", "--realtime: expected a factor (simulated seconds per wall second), got '2x'"},
    {"inf", "--realtime needs a finite factor > 0, got 'inf'"},
    {"nan", "--realtime needs a finite factor > 0, got 'nan'"},
    {"-2", "--realtime needs a finite factor > 0, got '-2'"},
    {"0", "--realtime needs a finite factor > 0, got '0'"},
    {"1e999", "--realtime: '1e999' is out of range"},
    {"2000", "--realtime: at most 100 for this scenario (physics.rate_hz 20): the world is stepped every "
             "1 / (rate_hz x factor) wall seconds, and below 0.5 ms per step it falls behind the wall clock"},
  };
  for (const auto& [value, message] : cases) {
    const CliRun run = run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--realtime=" + value});
    expect_exit(run, 1);
    EXPECT_THAT(run.err, HasSubstr(message)) << value;
  }
}

TEST(Terminal, TheProgressBarShowsAtOnceAndQuietDrawsNone) {
  ScratchDir dir;
  CliOptions on_terminal;
  on_terminal.terminal = true;
  const CliRun shown = run_hemuro({"run", "scenarios/empty.yaml", "--out", (dir.path() / "a").string()}, on_terminal);
  expect_exit(shown, 0);
  EXPECT_THAT(shown.out, HasSubstr("0/4 missions  t = 0.0 s simulated")) << "the bar before the first event";
  EXPECT_THAT(shown.out, HasSubstr("Executing M0"));
  EXPECT_THAT(shown.out, ::testing::ContainsRegex("\\[[0-9]+\\.[0-9]{4} s\\]\\[[A-Za-z0-9_]+\\] Executing M0"))
    << "event lines carry the simulated time, as events.log does";
  const CliRun quiet =
    run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--out", (dir.path() / "b").string()}, on_terminal);
  expect_exit(quiet, 0);
  EXPECT_THAT(quiet.out, HasSubstr("4 offered, 4 completed"));
  EXPECT_THAT(quiet.out, AllOf(Not(HasSubstr("missions  t =")), Not(HasSubstr("Executing"))));
}

TEST(Check, CountsAreSingularOrPlural) {
  const CliRun run = run_hemuro({"check", "scenarios/empty.yaml"});
  expect_exit(run, 0);
  EXPECT_THAT(run.out, AllOf(HasSubstr("(kinematic backend, 1 shape, 0 triangles, 14 named positions)"),
                             HasSubstr("3 spots"), Not(HasSubstr("1 shapes"))));
}

TEST(Outputs, TheDefaultFolderIsOutSlashTheScenarioName) {
  ScratchDir dir;
  std::string text = hostile::scenario();
  text.erase(0, text.find('\n') + 1);  // no name: the stem, made a safe folder name
  hostile::write_file(dir.path() / "my scenario.yaml", text);
  CliOptions here;
  here.cwd = dir.path();
  expect_exit(run_hemuro({"run", "my scenario.yaml", "--quiet"}, here), 0);
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "my_scenario" / "summary.json"));
  hostile::write_file(dir.path() / "escape.yaml", hostile::scenario({{"name", "../../escaped"}}));
  expect_exit(run_hemuro({"run", "escape.yaml", "--quiet"}, here), 1);
  EXPECT_FALSE(fs::exists(dir.path().parent_path() / "escaped"));
  EXPECT_FALSE(fs::exists(dir.path() / "escaped"));
}

} // namespace
} // namespace hemuro::test
