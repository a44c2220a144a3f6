// Reports: what the charts hold for a history built here, and that the pages
// are self-contained (nothing to fetch).

#include "config/scenario_file.hpp"
#include "history/figures.hpp"
#include "physics/static_world.hpp"
#include "report/batch_report.hpp"
#include "history/refusals.hpp"
#include "report/charts.hpp"
#include "report/fleet_charts.hpp"
#include "report/palette.hpp"
#include "report/run_report.hpp"
#include "report/run_story.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <regex>
#include <set>
#include <string>

using namespace hemuro;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

config::Scenario two_robots() {
  auto s = config::load_scenario(std::string{HEMURO_SOURCE_DIR} + "/test/config/fixtures/parameters.yaml", {{"fleet", "2"}});
  config::resolve_positions(s, {});
  return s;
}

history::Event event(double t, history::Kind kind, const std::string& robot, const std::string& mission = "") {
  history::Event e;
  e.time = t;
  e.kind = kind;
  e.robot = robot;
  e.mission = mission;
  if (!mission.empty()) e.owner = "CS1";  // a mission's events name its owner; a charging sequence has none
  return e;
}

history::Event step(double t, const std::string& robot, const std::string& mission, const std::string& name,
                    const std::string& kind) {
  auto e = event(t, history::Kind::execution_step, robot, mission);
  e.name = name;
  e.reason = kind;
  return e;
}

history::Event sample(double t, const std::string& robot, double x, double y, double battery) {
  auto e = event(t, history::Kind::robot_sample, robot);
  e.position = {x, y, 0};
  e.battery = battery;
  return e;
}

history::Event ended(double t, const std::string& robot, const std::string& mission, bool ok, const std::string& reason = "") {
  auto e = event(t, history::Kind::execution_ended, robot, mission);
  e.ok = ok;
  e.reason = reason;
  return e;
}

// R1 does M01; R2 starts M02, goes low and gives it back, charges; R1 then does M02.
history::History built_history() {
  using history::Kind;
  history::History h;
  h.push_back(event(5, Kind::execution_began, "R1", "M01"));
  h.push_back(step(5, "R1", "M01", "moveBaseGoal", "travel"));
  h.push_back(event(6, Kind::execution_began, "R2", "M02"));
  h.push_back(step(6, "R2", "M02", "moveBaseGoal", "travel"));
  h.push_back(sample(10, "R1", 3, 0, 78));
  h.push_back(sample(11, "R2", 9, 1, 31));
  auto realloc = event(15, Kind::mission_reallocated, "R2", "M02");
  realloc.reason = "low_battery";
  h.push_back(realloc);
  h.push_back(ended(15, "R2", "M02", false, "low_battery"));
  auto request = event(15, Kind::charge_requested, "R2");
  request.battery = 29;
  h.push_back(request);
  h.push_back(step(20, "R1", "M01", "takePicture", "task"));
  h.push_back(ended(25, "R1", "M01", true));
  auto docked = event(30, Kind::spot_occupied, "R2");
  docked.station = "CS1/Spot1";
  docked.battery = 25;
  h.push_back(docked);
  h.push_back(event(40, Kind::execution_began, "R1", "M02"));
  h.push_back(step(40, "R1", "M02", "moveBaseGoal", "travel"));
  h.push_back(sample(45, "R1", 8, 0, 70));
  auto full = event(50, Kind::charge_ended, "R2");
  full.ok = true;
  full.battery = 100;
  h.push_back(full);
  h.push_back(step(60, "R1", "M02", "takePicture", "task"));
  h.push_back(ended(70, "R1", "M02", true));
  return h;
}

runtime::RunResult built_result() {
  runtime::RunResult r;
  auto& s = r.summary;
  s.scenario = "params_2";
  s.missions_declared = 2;
  s.missions_completed = 2;
  s.makespan_s = 70;
  s.sim_end_s = 70;
  s.reallocations = 1;
  s.reallocations_by_reason["low_battery"] = 1;
  s.charging_requests = 1;
  s.robots["R1"].missions_completed = 2;
  s.robots["R2"].missions_completed = 0;
  history::MissionRow m1;
  m1.id = "M01", m1.task = "inspectPlace", m1.owner = "CS1", m1.executor = "R1", m1.started = 5, m1.finished = 25;
  m1.status = "Complete";
  history::MissionRow m2 = m1;
  m2.id = "M02", m2.started = 40, m2.finished = 70, m2.reallocations = 1, m2.reasons = {"low_battery"};
  r.missions = {m1, m2};
  return r;
}

} // namespace

TEST(RunStory, ExecutionsStepsChargingAndRedirectionsFromTheHistory) {
  const auto story = report::story_of(two_robots(), built_result(), built_history());
  EXPECT_TRUE(story.from_history);
  ASSERT_EQ(story.executions.size(), 3u);
  EXPECT_EQ(story.executions[0].mission, "M01");
  ASSERT_EQ(story.executions[0].steps.size(), 2u);
  EXPECT_EQ(story.executions[0].steps[0].end, 20.0) << "a step lasts until the next one";
  EXPECT_EQ(story.executions[0].steps[1].end, 25.0) << "the last one until the execution ends";
  EXPECT_FALSE(story.executions[1].completed);
  EXPECT_EQ(story.executions[1].outcome, "low_battery");
  ASSERT_EQ(story.charging.size(), 1u);
  EXPECT_EQ(story.charging[0].start, 30.0);
  EXPECT_EQ(story.charging[0].end, 50.0);
  ASSERT_EQ(story.redirections.size(), 1u);
  EXPECT_EQ(story.redirections[0].reason, "low_battery");
  EXPECT_EQ(story.charging_requests.at("R2"), 1u);
  ASSERT_EQ(story.robots.size(), 2u);
  EXPECT_EQ(story.robots[1].battery.size(), 5u) << "the start level, then every event with a level";
  EXPECT_EQ(story.robots[0].path.size(), 3u) << "the start, then every sample";
  EXPECT_EQ(history::energy_used(built_history()).at("R2"), 31.0 - 25.0);
}

TEST(RunStory, WithoutAHistoryTheMissionRowsGiveTheExecutions) {
  const auto story = report::story_of(two_robots(), built_result(), {});
  EXPECT_FALSE(story.from_history);
  ASSERT_EQ(story.executions.size(), 2u);
  EXPECT_TRUE(story.executions[1].completed);
  EXPECT_TRUE(story.executions[1].steps.empty());
  EXPECT_EQ(story.robots[0].battery.size(), 1u);
}

TEST(Charts, TheTimelineHasABarPerExecutionAndAStepPerStep) {
  const auto svg = report::timeline_svg(report::story_of(two_robots(), built_result(), built_history()));
  EXPECT_EQ(occurrences(svg, "<g class=\"execution"), 3u);
  EXPECT_EQ(occurrences(svg, "<g class=\"execution completed\""), 2u);
  EXPECT_EQ(occurrences(svg, "data-kind=\"travel\""), 3u);
  EXPECT_EQ(occurrences(svg, "data-kind=\"task\""), 2u);
  EXPECT_EQ(occurrences(svg, "class=\"charging\""), 1u);
  EXPECT_EQ(occurrences(svg, "<g class=\"redirection\" data-robot=\"R2\" data-reason=\"low_battery\""), 1u);
  EXPECT_THAT(svg, HasSubstr("M02 redirected by R2 at 15 s: low_battery"));
}

TEST(Charts, TheBatteryChartHasASeriesPerRobotAndTheThreshold) {
  const auto svg = report::battery_svg(report::story_of(two_robots(), built_result(), built_history()), 30);
  EXPECT_EQ(occurrences(svg, "class=\"battery-series\""), 2u);
  EXPECT_EQ(occurrences(svg, "data-robot=\"R1\""), 1u);
  EXPECT_EQ(occurrences(svg, "class=\"threshold\""), 1u);
  EXPECT_THAT(svg, HasSubstr("30 % threshold"));
  // Plot 260 px high from y = 30: 30 % lies at 30 + 260 * 0.7 = 212.
  EXPECT_THAT(svg, HasSubstr("y1=\"212\" x2=\"940\" y2=\"212\" class=\"threshold\""));
}

TEST(Charts, TheFiguresHoldTheCounts) {
  const auto story = report::story_of(two_robots(), built_result(), built_history());
  const auto svg = report::figures_svg(story, built_result());
  EXPECT_EQ(occurrences(svg, "class=\"panel\""), 4u);
  EXPECT_THAT(svg, HasSubstr("data-category=\"R1\" data-series=\"completed\" data-value=\"2\""));
  EXPECT_THAT(svg, HasSubstr("data-category=\"R2\" data-series=\"redirected\" data-value=\"1\""));
  EXPECT_THAT(svg, HasSubstr("data-category=\"R2\" data-series=\"charging requests\" data-value=\"1\""));
  EXPECT_THAT(svg, HasSubstr("data-category=\"CS1\" data-series=\"missions offered\" data-value=\"2\""));
  EXPECT_THAT(svg, HasSubstr("data-category=\"low_battery\" data-series=\"redirections\" data-value=\"1\""));
}

TEST(Charts, TheMapProjectsTheGeometryAndDrawsPathsAndPositions) {
  physics::StaticWorld world;
  physics::Shape box;
  box.kind = physics::ShapeKind::box;
  box.size = {2, 1, 1};
  box.pose.translation() = physics::Vec3{5, 2, 0.5};
  physics::Shape ceiling = box;
  ceiling.pose.translation() = physics::Vec3{5, 2, 3.0};
  world.shapes = {box, ceiling};
  world.waypoints["Dock"] = {1, 1, 0};
  const auto scenario = two_robots();
  const auto svg = report::map_svg(report::story_of(scenario, built_result(), built_history()), world, scenario);
  EXPECT_EQ(occurrences(svg, "class=\"path\""), 2u);
  EXPECT_EQ(occurrences(svg, "class=\"geometry\""), 1u);
  EXPECT_EQ(occurrences(svg, "Z "), 1u) << "the box at the floor, not the one above head height";
  for (const char* name : {"Dock", "A", "B", "CS"}) EXPECT_THAT(svg, HasSubstr("data-name=\"" + std::string{name} + "\""));
  EXPECT_THAT(svg, HasSubstr("class=\"station\" data-name=\"CS1\""));
}

TEST(RunReport, TheCommentedPageNeedsNothingFromTheNetwork) {
  const auto scenario = two_robots();
  const auto result = built_result();
  const auto history = built_history();
  physics::StaticWorld world;
  const auto html = report::run_report_html({scenario, result, history, world});
  EXPECT_THAT(html, HasSubstr("<h2>Timeline</h2>"));
  EXPECT_THAT(html, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"battery\""));
  EXPECT_THAT(html, HasSubstr("energy used</th><td>"));
  EXPECT_THAT(html, Not(HasSubstr("no history")));
  EXPECT_EQ(occurrences(html, "<tr class=\"mission\""), 2u);
  // Nothing that a browser would fetch: no scripts, links, images, imports or URLs but the SVG namespace.
  for (const char* fetch : {"<script", "<link", "<img", "@import", "url(", "src="}) EXPECT_THAT(html, Not(HasSubstr(fetch)));
  const std::regex url{"https?://[^\"]*"};
  for (auto it = std::sregex_iterator(html.begin(), html.end(), url); it != std::sregex_iterator(); ++it)
    EXPECT_EQ(it->str(), "http://www.w3.org/2000/svg");
  EXPECT_THAT(report::run_report_html({scenario, result, {}, world}), HasSubstr("This run has no history"));
}

namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs of the fixture's params_2 (fleet 2, published as 'another', 20 s): joint and contract_net, seeds 1 and 2.
std::vector<runtime::RunRecord> four_records() {
  std::vector<runtime::RunRecord> records;
  const double makespans[] = {30, 50, 40, 20};
  for (std::size_t i = 0; i < 4; ++i) {
    runtime::RunRecord r;
    r.index = i;
    r.scenario = "params_2";
    r.settings = {{"allocator", i < 2 ? "joint" : "contract_net"}};
    r.seed = i % 2 + 1;
    r.folder = runtime::run_folder(i, 4, "params", r.settings, r.seed).generic_string();
    r.makespan_s = makespans[i];
    r.missions = 1;
    r.reference_makespan_s = 20.0;
    r.reference = "another";
    records.push_back(r);
  }
  return records;
}

} // namespace

TEST(BatchReport, AWhiskerPerConfigurationAndAMarkPerPublishedResult) {
  const auto records = four_records();
  const auto configurations = runtime::batch_configurations(runtime::records_of(records));
  const auto svg = report::makespan_svg(configurations);
  EXPECT_EQ(occurrences(svg, "<g class=\"configuration\""), 2u);
  EXPECT_THAT(svg, HasSubstr("data-series=\"joint\" data-median=\"40\""));
  EXPECT_THAT(svg, HasSubstr("data-series=\"contract_net\" data-median=\"30\""));
  EXPECT_EQ(occurrences(svg, "<g class=\"reference\""), 1u) << "fleet 2: the fixture's 'another', 20 s";
  EXPECT_THAT(svg, HasSubstr("data-value=\"20\""));
  report::BatchFacts facts;
  facts.runs = 4;
  const auto html = report::batch_report_html(facts, configurations);
  EXPECT_THAT(html, HasSubstr("<td class=\"n\">+100 %</td>")) << "median 40 s against 20 s";
  EXPECT_THAT(html, HasSubstr("href=\"runs.html\"")) << "the runs are on pages of their own";
  EXPECT_EQ(occurrences(html, "<tr class=\"run\""), 0u);

  const auto dir = std::filesystem::temp_directory_path() / ("hemuro_batch_report_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  report::write_batch_report(dir, facts, runtime::records_of(records));
  const auto runs = read_text(dir / "runs.html");
  EXPECT_EQ(occurrences(runs, "<tr class=\"run\""), 4u);
  EXPECT_THAT(runs, HasSubstr("href=\"runs/001_params_allocator=joint_seed=1/report.html\""));
  std::filesystem::remove_all(dir);
}

// 10,000 runs: report.html is as small as for four (it aggregates the configurations), the runs are on
// pages of a thousand, and no page is large.
TEST(BatchReport, TenThousandRunsMakeASmallReportAndPagesOfAThousandRuns) {
  std::vector<runtime::RunRecord> records;
  for (std::size_t i = 0; i < 10000; ++i) {
    runtime::RunRecord r;
    r.index = i;
    r.scenario = "empty";
    r.seed = i + 1;
    r.folder = runtime::run_folder(i, 10000, "empty", {}, r.seed).generic_string();
    r.makespan_s = 50.0 + static_cast<double>(i % 7);
    r.missions = r.completed = 4;
    records.push_back(r);
  }
  const auto dir = std::filesystem::temp_directory_path() / ("hemuro_batch_report_10k_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  report::BatchFacts facts;
  facts.runs = records.size();
  const auto configurations = report::write_batch_report(dir, facts, runtime::records_of(records));
  ASSERT_EQ(configurations.size(), 1u);
  EXPECT_EQ(configurations[0].makespan_median, 53.0);
  const auto html = read_text(dir / "report.html");
  EXPECT_LT(html.size(), 40'000u);
  EXPECT_THAT(html, HasSubstr("10000 in 1 configurations"));
  for (std::size_t page = 1; page <= 10; ++page) {
    const auto file = dir / (page == 1 ? std::string{"runs.html"} : "runs-" + std::to_string(page) + ".html");
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const auto text = read_text(file);
    EXPECT_EQ(occurrences(text, "<tr class=\"run\""), 1000u) << file;
    EXPECT_LT(text.size(), 500'000u) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "runs-11.html"));
  EXPECT_THAT(read_text(dir / "runs-10.html"), HasSubstr("runs/10000_empty_seed=10000/report.html"));
  std::filesystem::remove_all(dir);
}

// -- reports that tell the truth about the run (issue 21) --

namespace {

// The scenario's one mission completed by R1, as a plain run has it.
runtime::RunResult plain_result(const config::Scenario& scenario) {
  runtime::RunResult r = built_result();
  r.summary.missions_declared = scenario.missions.size();
  r.summary.missions_completed = 1;
  r.summary.end_reason = "all_missions_done";
  r.missions.resize(1);
  r.missions[0].id = scenario.missions.front().id;
  return r;
}

std::string text_of_row(const std::string& html, const std::string& label) {
  const auto at = html.find("<th>" + label + "</th><td>");
  if (at == std::string::npos) return "(no row '" + label + "')";
  const auto from = at + label.size() + 13;
  return html.substr(from, html.find("</td>", from) - from);
}

} // namespace

TEST(RunReport, APlainRunIsComparedWithThePublishedResult) {
  const auto scenario = two_robots();
  const auto result = plain_result(scenario);
  physics::StaticWorld world;
  const auto html = report::run_report_html({scenario, result, built_history(), world});
  EXPECT_THAT(html, HasSubstr("data-compared=\"true\""));
  EXPECT_THAT(html, HasSubstr("20 s (another); this run: +250 %"));
  EXPECT_THAT(text_of_row(html, "missions"), HasSubstr("1 mission booked: 1 declared; 1 completed"));
  EXPECT_THAT(html, Not(HasSubstr("added during the run")));
}

TEST(RunReport, ASteeredRunCountsAndNamesWhatWasAddedAndCancelledAndIsNotCompared) {
  const auto scenario = two_robots();
  auto result = plain_result(scenario);
  history::MissionRow added = result.missions[0];
  added.id = "W1";
  history::MissionRow cancelled = added;
  cancelled.id = "W2";
  cancelled.status = "Cancelled";
  result.missions = {result.missions[0], added, cancelled};
  result.summary.missions_completed = 2;
  result.summary.missions_cancelled = 1;
  physics::StaticWorld world;
  const auto html = report::run_report_html({scenario, result, built_history(), world});
  EXPECT_THAT(text_of_row(html, "missions"),
              HasSubstr("3 missions booked: 1 declared, 2 added during the run; 2 completed, 1 cancelled"));
  EXPECT_EQ(text_of_row(html, "added during the run"), "W1, W2");
  EXPECT_EQ(text_of_row(html, "cancelled"), "W2");
  EXPECT_THAT(html, HasSubstr("data-compared=\"false\""));
  EXPECT_THAT(html, HasSubstr("this run: not compared: it was steered from outside (2 missions added, 1 mission cancelled)"));
  EXPECT_THAT(html, Not(HasSubstr("+250 %")));
  EXPECT_EQ(occurrences(html, "data-source=\"added\""), 2u);
  EXPECT_THAT(html, HasSubstr("<td>W1 (added)</td>"));
}

TEST(RunReport, ATimeLimitedRunSaysSoAndItsChartsEndAtTheLastEvent) {
  const auto scenario = two_robots();
  auto result = plain_result(scenario);
  result.summary.end_reason = "max_time";
  result.summary.sim_end_s = 36000;
  result.summary.missions_completed = 0;
  result.summary.missions_unfinished = 1;
  auto history = built_history();
  history::Event offered;  // offers nobody takes, until the time limit: not what the charts show
  offered.kind = history::Kind::mission_offered;
  offered.mission = "M09";
  offered.time = 35990;
  history.push_back(offered);
  history::Event stop;
  stop.kind = history::Kind::run_ended;
  stop.reason = "max_time";
  stop.time = 36000;
  history.push_back(stop);
  const auto story = report::story_of(scenario, result, history);
  EXPECT_EQ(story.end_time, 70.0) << "the last thing a robot did";
  EXPECT_EQ(story.stopped_at, 36000.0);
  physics::StaticWorld world;
  const auto html = report::run_report_html({scenario, result, history, world});
  EXPECT_THAT(html, HasSubstr("this run: not compared: it stopped at its time limit, 36000 s, with 1 mission open"));
  EXPECT_THAT(html, HasSubstr("This run stopped at its time limit at 36000 s with 1 mission open. The charts end at 70 s"));
  const auto timeline = report::timeline_svg(story);
  EXPECT_THAT(timeline, HasSubstr(">70</text>"));
  EXPECT_THAT(timeline, Not(HasSubstr(">36000</text>")));
  result.summary.end_reason = "interrupted";
  EXPECT_THAT(report::run_report_html({scenario, result, history, world}),
              HasSubstr("not compared: it was interrupted at 36000 s, with 1 mission open"));
}

TEST(RunReport, TheInvariantVerdictIsShown) {
  const auto scenario = two_robots();
  auto result = plain_result(scenario);
  result.summary.verdict.missions = 1;
  result.summary.verdict.events = 18;
  physics::StaticWorld world;
  auto html = report::run_report_html({scenario, result, built_history(), world});
  EXPECT_THAT(html, HasSubstr("<tr class=\"verdict\" data-ok=\"true\"><th>invariants</th><td>all hold ("));
  EXPECT_THAT(html, HasSubstr("1 mission, 18 events checked)"));
  result.summary.verdict.violations = {{"terminated", 36000, "the run ended by max_time with missions open"},
                                       {"single_executor", 12, "M01 ran on R1 and R2"}};
  html = report::run_report_html({scenario, result, built_history(), world});
  EXPECT_THAT(html, HasSubstr("data-ok=\"false\"><th>invariants</th><td>VIOLATED: single_executor 1, terminated 1"));
  EXPECT_EQ(occurrences(html, "<tr class=\"violation\">"), 2u);
  EXPECT_THAT(html, HasSubstr("M01 ran on R1 and R2"));
}

TEST(RunReport, ATripToChargeIsDrawnAsChargingWithTheRobotsName) {
  auto history = built_history();
  auto trip = event(16, history::Kind::execution_began, "R2", "R2#1");
  trip.owner.clear();  // the robot's own job
  trip.name = "lowBattery";
  history.push_back(trip);
  history.push_back(step(16, "R2", "R2#1", "goTo", "travel"));
  auto back = ended(29, "R2", "R2#1", true);
  back.owner.clear();
  history.push_back(back);
  std::stable_sort(history.begin(), history.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  const auto story = report::story_of(two_robots(), built_result(), history);
  const auto trip_it = std::find_if(story.executions.begin(), story.executions.end(),
                                    [](const report::Execution& e) { return e.mission == "R2#1"; });
  ASSERT_NE(trip_it, story.executions.end());
  EXPECT_EQ(trip_it->kind, "charging");
  EXPECT_TRUE(trip_it->ok);
  EXPECT_FALSE(trip_it->completed) << "not a mission completed";
  const auto svg = report::timeline_svg(story);
  EXPECT_THAT(svg, HasSubstr("<g class=\"execution own charging\" data-robot=\"R2\" data-mission=\"R2#1\" data-kind=\"charging\">"));
  EXPECT_THAT(svg, HasSubstr("R2&#39;s trip to charge (request R2#1): 16 to 29 s, done"));
  EXPECT_THAT(svg, HasSubstr(">charging</text>"));
  EXPECT_THAT(svg, Not(HasSubstr(">R2#1</text>")));
  const auto frame = svg.substr(svg.find("data-mission=\"R2#1\""), 400);
  EXPECT_THAT(frame, HasSubstr(std::string("stroke=\"") + report::colours::charging_frame + "\""));
  EXPECT_THAT(frame, Not(HasSubstr(report::colours::given_back)));
}

TEST(RunReport, NearMissesAndWaitsForAPlaceAreCountedAndOnTheRobotsTimeline) {
  auto history = built_history();
  auto near = event(12, history::Kind::near_miss, "R1");
  near.name = "R2";
  near.reason = "ground";
  near.value = 0.31;
  history.push_back(near);
  near.time = 44;
  near.reason = "air";
  near.value = 0.9;
  history.push_back(near);
  auto wait = event(48, history::Kind::place_waited, "R1");
  wait.name = "Door3";
  wait.value = 6;
  wait.detail = "R2";
  history.push_back(wait);
  const auto scenario = two_robots();
  const auto story = report::story_of(scenario, built_result(), history);
  ASSERT_EQ(story.near_misses.size(), 2u);
  ASSERT_EQ(story.place_waits.size(), 1u);
  EXPECT_EQ(story.place_waits[0].start, 42.0);
  physics::StaticWorld world;
  const auto html = report::run_report_html({scenario, plain_result(scenario), history, world});
  EXPECT_THAT(html, HasSubstr("data-count=\"2\"><th>near misses</th><td>2 (air 1, ground 1), the closest 0.31 m"));
  EXPECT_THAT(html, HasSubstr("data-count=\"1\"><th>waits for a place</th><td>1, 6 s in all; the longest 6 s, R1 at Door3"));
  const auto svg = report::timeline_svg(story);
  EXPECT_EQ(occurrences(svg, "<g class=\"near-miss\" data-robot=\"R1\" data-other=\"R2\""), 2u);
  EXPECT_THAT(svg, HasSubstr("near miss of R1 and R2 at 12 s: 0.31 m apart (ground)"));
  EXPECT_EQ(occurrences(svg, "<g class=\"place-wait\" data-robot=\"R1\" data-place=\"Door3\""), 1u);
  EXPECT_THAT(svg, HasSubstr("R1 waited 6 s for Door3 (held by R2), until 48 s"));
}

TEST(RunReport, AMissionThatWaitedSaysWhyInTheMissionList) {
  const auto scenario = two_robots();
  auto result = plain_result(scenario);
  auto history = built_history();
  auto waited = event(20, history::Kind::mission_unallocated, "", result.missions[0].id);
  waited.value = 3;
  waited.detail = history::refusals_detail({{"R1", planning::RefusalKind::unreachable, "no path to B"},
                                            {"R2", planning::RefusalKind::busy, ""}});
  history.push_back(waited);
  physics::StaticWorld world;
  auto html = report::run_report_html({scenario, result, history, world});
  EXPECT_THAT(html, HasSubstr("<th>why it waited</th>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"waited\" data-rounds=\"3\">R1: unreachable (no path to B); R2: busy (at 20 s, 3 "
                              "rounds without a bid)</td>"));
  EXPECT_THAT(text_of_row(html, "waited without a bid"), HasSubstr("1 mission"));
  history.back().detail = "not a list";  // written by something else: shown as it is
  html = report::run_report_html({scenario, result, history, world});
  EXPECT_THAT(html, HasSubstr("data-rounds=\"3\">not a list (at 20 s"));
}

TEST(Charts, RobotsHaveDistinctColoursThatAreNoStateAndSameModelRobotsDistinctDashes) {
  std::set<std::string> seen;
  std::set<std::string> states;
  for (const auto& [name, colour] : report::colours::states()) states.insert(colour);
  for (std::size_t i = 0; i < 200; ++i) {
    const auto c = report::colours::robot(i);
    EXPECT_TRUE(seen.insert(c).second) << "robot " << i << " repeats " << c;
    EXPECT_FALSE(states.count(c)) << "robot " << i << " has a state's colour " << c;
  }
  const auto svg = report::battery_svg(report::story_of(two_robots(), built_result(), built_history()), 30);
  const auto second = svg.substr(svg.find("data-robot=\"R2\""), 300);
  EXPECT_THAT(second, HasSubstr("stroke-dasharray=\"8 4\"")) << "R2 is R1's model";
  EXPECT_THAT(svg.substr(svg.find("data-robot=\"R1\""), 300), Not(HasSubstr("stroke-dasharray")));
}

// -- at scale: the fleet's aggregate, and a page per robot --

TEST(RunReport, ALargeFleetGetsTheAggregateAndAPagePerRobot) {
  auto scenario = two_robots();
  const auto first = scenario.robots.front();
  scenario.robots.clear();
  for (int i = 0; i < 30; ++i) {
    auto r = first;
    r.name = i == 7 ? "R 7/odd" : "R" + std::to_string(i + 1);
    scenario.robots.push_back(r);
  }
  const auto result = built_result();  // R1 and R2 ran, the others idled
  const auto history = built_history();
  physics::StaticWorld world;
  const report::RunReportInput in{scenario, result, history, world};
  ASSERT_TRUE(report::aggregate_report(in));
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "aggregate_report";
  std::filesystem::remove_all(dir);
  report::write_run_report(dir, in);
  const auto html = [&] {
    std::ifstream f(dir / "report.html");
    return std::string(std::istreambuf_iterator<char>(f), {});
  }();
  EXPECT_THAT(html, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"activity\""));
  EXPECT_THAT(html, HasSubstr("class=\"battery fleet\""));
  EXPECT_THAT(html, HasSubstr("data-model=\"generic_ugv\" data-robots=\"30\""));
  EXPECT_THAT(html, HasSubstr("data-panel=\"completions\""));
  EXPECT_THAT(html, HasSubstr("<g class=\"density\""));
  EXPECT_THAT(html, Not(HasSubstr("class=\"battery-series\""))) << "no line per robot";
  EXPECT_THAT(html, Not(HasSubstr("<g class=\"execution")));
  EXPECT_EQ(occurrences(html, "<tr class=\"robot\">"), 30u);
  EXPECT_THAT(html, HasSubstr("<a href=\"robots/0000_R1.html\">R1</a>"));
  EXPECT_THAT(html, HasSubstr("<a href=\"robots/0007_R_7_odd.html\">R 7/odd</a>")) << "a safe file name";
  EXPECT_THAT(html, HasSubstr("Of 2 missions, 0 did not complete."));
  for (const char* fetch : {"<script", "<link", "<img", "src="}) EXPECT_THAT(html, Not(HasSubstr(fetch)));
  // The activity holds the robots on a mission: R1 and R2 at 6 to 15 s, R1 alone later.
  const auto activity = report::activity_svg(report::story_of(scenario, result, history));
  EXPECT_THAT(activity, HasSubstr("data-bins=\"200\""));
  EXPECT_THAT(activity, HasSubstr("data-t=\"7\" data-missions=\"2\" data-charging=\"0\" data-idle=\"28\""));
  EXPECT_THAT(activity, HasSubstr("data-t=\"49\" data-missions=\"1\""));
  // Each robot's page: its figures, its own timeline and the missions it ran.
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(dir / "robots"), {}), 30);
  std::ifstream page(dir / "robots/0000_R1.html");
  const std::string r1(std::istreambuf_iterator<char>(page), {});
  EXPECT_THAT(r1, HasSubstr("<h1>R1 (generic_ugv)</h1>"));
  EXPECT_THAT(r1, HasSubstr("<a href=\"../report.html\">"));
  EXPECT_EQ(occurrences(r1, "<g class=\"execution completed\" data-robot=\"R1\""), 2u);
  EXPECT_THAT(r1, Not(HasSubstr("data-robot=\"R2\"")));
  EXPECT_EQ(occurrences(r1, "<tr class=\"mission\""), 2u);
}
