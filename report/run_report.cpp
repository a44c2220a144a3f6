#include "report/run_report.hpp"

#include "history/jsonl.hpp"
#include "report/charts.hpp"
#include "report/html.hpp"
#include "report/run_facts.hpp"
#include "report/run_story.hpp"
#include "report/svg.hpp"

#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>

namespace hemuro::report {

namespace {

struct Charts {
  RunStory story;
  std::string timeline, battery, figures, map;
};

Charts charts_of(const RunReportInput& in) {
  Charts c{story_of(in.scenario, in.result, in.history), {}, {}, {}, {}};
  c.timeline = timeline_svg(c.story);
  c.battery = battery_svg(c.story, in.scenario.battery.low_threshold);
  c.figures = figures_svg(c.story, in.result);
  c.map = map_svg(c.story, in.world, in.scenario);
  return c;
}

std::string seconds(double s) { return s < 0 ? "" : num(s); }

std::string robots_table(const RunReportInput& in) {
  std::string out = "<table>\n<tr><th>robot</th><th>model</th><th>start battery</th><th>completed</th>"
                    "<th>distance [m]</th><th>battery at end</th><th>status at end</th></tr>\n";
  for (const auto& r : in.scenario.robots) {
    const auto it = in.result.summary.robots.find(r.name);
    const runtime::RobotFigures f = it == in.result.summary.robots.end() ? runtime::RobotFigures{} : it->second;
    out += "<tr><td>" + escape(r.name) + "</td><td>" + escape(r.model) + "</td><td class=\"n\">" + num(r.battery) +
           " %</td><td class=\"n\">" + std::to_string(f.missions_completed) + "</td><td class=\"n\">" +
           num(f.distance_m) + "</td><td class=\"n\">" + (f.battery_end < 0 ? "" : num(f.battery_end) + " %") +
           "</td><td>" + escape(f.status_end) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string missions_table(const RunReportInput& in, const RunStory& story) {
  std::string out = "<table class=\"missions\">\n<tr><th>mission</th><th>task</th><th>owner</th><th>executor</th>"
                    "<th>offered [s]</th><th>started [s]</th><th>finished [s]</th><th>deadline [s]</th>"
                    "<th>estimated [s]</th><th>actual [s]</th><th>status</th><th>auctions</th><th>redirections</th>"
                    "<th>why it waited</th></tr>\n";
  const std::set<std::string> added(story.added.begin(), story.added.end());
  for (const auto& m : in.result.missions) {
    std::string reasons;
    for (const auto& r : m.reasons) reasons += (reasons.empty() ? "" : ", ") + r;
    const auto waited = story.waiting.find(m.id);
    const bool was_added = added.count(m.id) > 0;
    out += "<tr class=\"mission\" data-status=\"" + escape(m.status) + "\" data-source=\"" +
           (was_added ? "added" : "declared") + "\"><td>" + escape(m.id) + (was_added ? " (added)" : "") + "</td><td>" +
           escape(m.task) + "</td><td>" + escape(m.owner) + "</td><td>" + escape(m.executor) + "</td><td class=\"n\">" +
           seconds(m.offered) + "</td><td class=\"n\">" + seconds(m.started) + "</td><td class=\"n\">" +
           seconds(m.finished) + "</td><td class=\"n\">" + num(m.deadline) + "</td><td class=\"n\">" +
           (m.allocated >= 0 ? num(m.estimated) : "") + "</td><td class=\"n\">" + seconds(m.actual) + "</td><td>" +
           escape(m.status) + "</td><td class=\"n\">" + std::to_string(m.auctions) + "</td><td>" +
           std::to_string(m.reallocations) + (reasons.empty() ? "" : " (" + escape(reasons) + ")") + "</td>" +
           (waited == story.waiting.end()
              ? std::string("<td></td>")
              : "<td class=\"waited\" data-rounds=\"" + std::to_string(waited->second.rounds) + "\">" +
                  escape(describe(waited->second)) + " (at " + num(waited->second.time) + " s, " +
                  std::to_string(waited->second.rounds) + " rounds without a bid)</td>") +
           "</tr>\n";
  }
  return out + "</table>\n";
}


std::string html_of(const RunReportInput& in, const Charts& c) {
  const auto& s = in.result.summary;
  std::string body = "<h1>Run report: " + escape(s.scenario) + "</h1>\n<p class=\"how\">Scenario file " +
                     escape(in.scenario.file) + ". All times are simulated seconds from the start of the run.</p>\n";
  if (in.history.empty())
    body += "<p class=\"note\">This run has no history (history.jsonl): the timeline shows each mission's last "
            "execution from missions.csv, without its steps, and the battery levels, paths and per-robot "
            "redirections are not known.</p>\n";
  body += stop_note_html(in, c.story);
  body += "<h2>Summary</h2>\n" + facts_html(in, c.story) + violations_html(in.result.summary.verdict) +
          "<h3>Robots</h3>\n" + robots_table(in);
  body += "<h2>Timeline</h2>\n<p class=\"how\">One row per robot. A framed bar is one execution of a mission, from "
          "its start to its end (dark blue frame: completed, red: given back, dashed: still running when the run "
          "stopped); inside it, light blue is travel, orange a task step such as a pick-up or a picture. A robot's "
          "trip to charge is a bar with a green frame labelled charging, its time docked at a spot green. Grey is "
          "idle time. A red triangle marks a mission the robot gave back, with the reason; a pink diamond a near "
          "miss with another robot; a thin orange bar under a row a wait for a place another robot held. Hover for "
          "details.</p>\n<div class=\"chart\">" +
          c.timeline + "</div>\n";
  body += "<h2>Battery</h2>\n<p class=\"how\">Each robot's battery level over time, in its colour (robots of "
          "the same model dashed differently, so that lines on top of each other show). At or below the dashed red "
          "line a robot stops taking missions and goes charging; rises are charging at a station's spot.</p>\n"
          "<div class=\"chart\">" + c.battery + "</div>\n";
  body += "<h2>Missions and redirections</h2>\n<p class=\"how\">The original HeMuRo's four figures: who offered "
          "missions and who asked for charging; how many missions each robot completed; completions against "
          "missions given back; why missions were given back.</p>\n<div class=\"chart\">" + c.figures + "</div>\n";
  body += "<h2>Map</h2>\n<p class=\"how\">The world seen from above (north up): walls and furniture between the "
          "floor and 2 m in grey, named positions as dots, stations as green squares, each robot's driven (or "
          "flown) path in its colour from its start dot.</p>\n<div class=\"chart\">" + c.map + "</div>\n";
  body += "<h2>Missions</h2>\n" + missions_table(in, c.story);
  body += "<p class=\"how\">Written by hemuro beside events.log, missions.csv and summary.json; the charts are also "
          "timeline.svg, battery.svg, figures.svg and map.svg.</p>\n";
  return page("hemuro: " + s.scenario + " (seed " + std::to_string(s.seed) + ")", body);
}

} // namespace

std::string run_report_html(const RunReportInput& input) { return html_of(input, charts_of(input)); }

void write_run_report(const std::filesystem::path& dir, const RunReportInput& input) {
  const Charts c = charts_of(input);
  std::filesystem::create_directories(dir);
  write_file(dir / "timeline.svg", c.timeline);
  write_file(dir / "battery.svg", c.battery);
  write_file(dir / "figures.svg", c.figures);
  write_file(dir / "map.svg", c.map);
  write_file(dir / "report.html", html_of(input, c));
}

} // namespace hemuro::report
