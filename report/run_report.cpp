#include "report/run_report.hpp"

#include "history/jsonl.hpp"
#include "report/charts.hpp"
#include "report/fleet_charts.hpp"
#include "report/html.hpp"
#include "report/robot_pages.hpp"
#include "report/run_facts.hpp"
#include "report/run_story.hpp"
#include "report/run_tables.hpp"
#include "report/svg.hpp"

#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

namespace hemuro::report {

namespace {

struct Charts {
  RunStory story;
  bool aggregate = false;
  std::string timeline, battery, figures, map;
};

Charts charts_of(const RunReportInput& in) {
  Charts c{story_of(in.scenario, in.result, in.history), aggregate_report(in), {}, {}, {}, {}};
  const double low = in.scenario.battery.low_threshold;
  c.timeline = c.aggregate ? activity_svg(c.story) : timeline_svg(c.story);
  c.battery = c.aggregate ? battery_bands_svg(c.story, low) : battery_svg(c.story, low);
  c.figures = c.aggregate ? fleet_figures_svg(c.story, in.result) : figures_svg(c.story, in.result);
  c.map = map_svg(c.story, in.world, in.scenario, c.aggregate ? PathStyle::density : PathStyle::lines);
  return c;
}

constexpr const char* timeline_how =
  "One row per robot. A framed bar is one execution of a mission, from its start to its end (dark blue frame: "
  "completed, red: given back, dashed: still running when the run stopped); inside it, light blue is travel, orange "
  "a task step such as a pick-up or a picture. A robot's trip to charge is a bar with a green frame labelled "
  "charging, its time docked at a spot green. Grey is idle time. A red triangle marks a mission the robot gave back, "
  "with the reason; a pink diamond a near miss with another robot; a thin orange bar under a row a wait for a place "
  "another robot held. Hover for details.";
constexpr const char* activity_how =
  "How many robots were on a mission (blue), on a trip to charge or docked at a spot (green) and idle (grey), on "
  "average over each of the chart's 200 columns; hover a column for its figures. Each robot's own timeline is on "
  "its page (the robots table below links them).";
constexpr const char* battery_how =
  "Each robot's battery level over time, in its colour (robots of the same model dashed differently, so that lines "
  "on top of each other show). At or below the dashed red line a robot stops taking missions and goes charging; "
  "rises are charging at a station's spot.";
constexpr const char* bands_how =
  "Per robot model, the median battery level of its robots over time, shaded from the lowest to the highest. At or "
  "below the dashed red line a robot stops taking missions and goes charging.";
constexpr const char* figures_how =
  "The original HeMuRo's four figures: who offered missions and who asked for charging; how many missions each robot "
  "completed; completions against missions given back; why missions were given back.";
constexpr const char* fleet_figures_how =
  "The original HeMuRo's figures for a fleet: the missions each owner offered; how many robots completed how many "
  "missions; how many robots gave how many missions back; why missions were given back.";

// The missions table: every mission, or (an aggregate report) those that did not complete, up to a bound.
std::string missions_section(const RunReportInput& in, const Charts& c) {
  std::vector<const history::MissionRow*> rows;
  for (const auto& m : in.result.missions)
    if (!c.aggregate || (m.status != "Complete" && rows.size() < aggregate_mission_rows)) rows.push_back(&m);
  if (!c.aggregate) return missions_table_html(rows, c.story);
  std::size_t not_completed = 0;
  for (const auto& m : in.result.missions) not_completed += m.status != "Complete";
  std::string out = "<p class=\"how\">Of " + std::to_string(in.result.missions.size()) + " missions, " +
                    std::to_string(not_completed) + " did not complete";
  out += not_completed == 0 ? "." : rows.size() < not_completed ? "; the first " + std::to_string(rows.size()) + " are below." : ": they are below.";
  out += " Every mission is in missions.csv, and each robot's on its page.</p>\n";
  return out + (rows.empty() ? std::string{} : missions_table_html(rows, c.story));
}

std::string html_of(const RunReportInput& in, const Charts& c, const std::vector<std::string>& pages) {
  const auto& s = in.result.summary;
  std::string body = "<h1>Run report: " + escape(s.scenario) + "</h1>\n<p class=\"how\">Scenario file " +
                     escape(in.scenario.file) + ". All times are simulated seconds from the start of the run.</p>\n";
  if (in.history.empty())
    body += "<p class=\"note\">This run has no history (history.jsonl): the timeline shows each mission's last "
            "execution from missions.csv, without its steps, and the battery levels, paths and per-robot "
            "redirections are not known.</p>\n";
  body += stop_note_html(in, c.story);
  body += "<h2>Summary</h2>\n" + facts_html(in, c.story) + violations_html(in.result.summary.verdict) +
          (c.aggregate ? std::string{} : "<h3>Robots</h3>\n" + robots_table_html(in, pages));
  if (c.aggregate)
    body += "<p class=\"note aggregate\">A fleet of " + std::to_string(in.scenario.robots.size()) + " robots and " +
            std::to_string(in.result.missions.size()) + " missions: the charts show the fleet as a whole, and each "
            "robot's detail is on its page (the robots table, after the map, links them).</p>\n";
  auto section = [](const char* title, const char* how, const std::string& chart) {
    return "<h2>" + std::string(title) + "</h2>\n<p class=\"how\">" + how + "</p>\n<div class=\"chart\">" + chart + "</div>\n";
  };
  body += section(c.aggregate ? "Fleet activity" : "Timeline", c.aggregate ? activity_how : timeline_how, c.timeline);
  body += section("Battery", c.aggregate ? bands_how : battery_how, c.battery);
  body += section("Missions and redirections", c.aggregate ? fleet_figures_how : figures_how, c.figures);
  body += section("Map",
                  c.aggregate ? "The world seen from above (north up): walls and furniture between the floor and 2 m in "
                                "grey, named positions as dots, stations as green squares, and where the fleet drove: "
                                "the darker a cell, the more often robots drove through it."
                              : "The world seen from above (north up): walls and furniture between the floor and 2 m in "
                                "grey, named positions as dots, stations as green squares, each robot's driven (or "
                                "flown) path in its colour from its start dot.",
                  c.map);
  if (c.aggregate) body += "<h2>Robots</h2>\n<p class=\"how\">Each robot's name opens its page.</p>\n" + robots_table_html(in, pages);
  body += "<h2>Missions</h2>\n" + missions_section(in, c);
  body += "<p class=\"how\">Written by hemuro beside events.log, missions.csv and summary.json; the charts are also "
          "timeline.svg, battery.svg, figures.svg and map.svg.</p>\n";
  return page("hemuro: " + s.scenario + " (seed " + std::to_string(s.seed) + ")", body);
}

} // namespace

bool aggregate_report(const RunReportInput& in) {
  return in.scenario.robots.size() > detail_robots || in.result.missions.size() > detail_missions;
}

std::string run_report_html(const RunReportInput& input, const std::vector<std::string>& pages) {
  return html_of(input, charts_of(input), pages);
}

void write_run_report(const std::filesystem::path& dir, const RunReportInput& input) {
  const Charts c = charts_of(input);
  std::filesystem::create_directories(dir);
  std::filesystem::remove_all(dir / "robots");  // an earlier run's pages
  const std::vector<std::string> pages = c.aggregate ? write_robot_pages(dir, input, c.story) : std::vector<std::string>{};
  write_file(dir / "timeline.svg", c.timeline);
  write_file(dir / "battery.svg", c.battery);
  write_file(dir / "figures.svg", c.figures);
  write_file(dir / "map.svg", c.map);
  write_file(dir / "report.html", html_of(input, c, pages));
}

} // namespace hemuro::report
