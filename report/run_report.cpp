#include "report/run_report.hpp"

#include "config/reference_results.hpp"
#include "history/figures.hpp"
#include "history/jsonl.hpp"
#include "report/charts.hpp"
#include "report/html.hpp"
#include "report/run_story.hpp"
#include "report/svg.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace hemuro::report {

namespace {

struct Charts {
  std::string timeline, battery, figures, map;
};

Charts charts_of(const RunReportInput& in) {
  const RunStory story = story_of(in.scenario, in.result, in.history);
  return {timeline_svg(story), battery_svg(story, in.scenario.battery.low_threshold), figures_svg(story, in.result),
          map_svg(story, in.world, in.scenario)};
}

std::string seconds(double s) { return s < 0 ? "" : num(s); }

std::string facts(const RunReportInput& in) {
  const auto& s = in.result.summary;
  std::string out = "<table class=\"facts\">\n";
  std::string parameters;
  for (const auto& p : in.scenario.parameters) parameters += (parameters.empty() ? "" : ", ") + p.decl.name + " = " + p.value;
  if (!parameters.empty()) out += row("parameters", parameters);
  out += row("seed, allocator, backend", std::to_string(s.seed) + ", " + s.allocator + ", " + s.backend);
  out += row("missions", std::to_string(s.missions_declared) + " declared: " + std::to_string(s.missions_completed) +
                           " completed, " + std::to_string(s.missions_failed) + " failed, " +
                           std::to_string(s.missions_lost) + " lost, " + std::to_string(s.missions_unfinished) +
                           " unfinished (" + s.end_reason + ")");
  out += row("makespan", num(s.makespan_s) + " s simulated (the last mission's end)");
  if (const auto* ref = config::matching_reference(in.scenario.references, in.scenario.parameters))
    out += row("published result", num(ref->makespan_s) + " s (" + ref->source + "); this run: " +
                                      num((s.makespan_s - ref->makespan_s) / ref->makespan_s * 100.0) + " %");
  std::string reasons;
  for (const auto& [reason, n] : s.reallocations_by_reason) reasons += ", " + reason + " " + std::to_string(n);
  out += row("redirections", std::to_string(s.reallocations) + reasons);
  out += row("charging", std::to_string(s.charging_requests) + " requests, " + std::to_string(s.charging_completed) +
                           " completed");
  if (!in.history.empty()) {
    double used = 0;
    for (const auto& [robot, u] : history::energy_used(in.history)) used += u;
    out += row("energy used", num(used) + " % of a battery, all robots together");
  }
  out += row("collisions", std::to_string(s.collisions_robot_world) + " robot-world, " +
                             std::to_string(s.collisions_robot_robot) + " robot-robot");
  out += row("messages", std::to_string(s.messages) + " between actors");
  out += row("wall time", num(s.wall_s) + " s, " + std::to_string(static_cast<long long>(s.realtime_factor)) +
                            " times real time");
  return out + "</table>\n";
}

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

std::string missions_table(const RunReportInput& in) {
  std::string out = "<table class=\"missions\">\n<tr><th>mission</th><th>task</th><th>owner</th><th>executor</th>"
                    "<th>offered [s]</th><th>started [s]</th><th>finished [s]</th><th>deadline [s]</th>"
                    "<th>estimated [s]</th><th>actual [s]</th><th>status</th><th>auctions</th><th>redirections</th></tr>\n";
  for (const auto& m : in.result.missions) {
    std::string reasons;
    for (const auto& r : m.reasons) reasons += (reasons.empty() ? "" : ", ") + r;
    out += "<tr class=\"mission\" data-status=\"" + escape(m.status) + "\"><td>" + escape(m.id) + "</td><td>" +
           escape(m.task) + "</td><td>" + escape(m.owner) + "</td><td>" + escape(m.executor) + "</td><td class=\"n\">" +
           seconds(m.offered) + "</td><td class=\"n\">" + seconds(m.started) + "</td><td class=\"n\">" +
           seconds(m.finished) + "</td><td class=\"n\">" + num(m.deadline) + "</td><td class=\"n\">" +
           (m.allocated >= 0 ? num(m.estimated) : "") + "</td><td class=\"n\">" + seconds(m.actual) + "</td><td>" +
           escape(m.status) + "</td><td class=\"n\">" + std::to_string(m.auctions) + "</td><td>" +
           std::to_string(m.reallocations) + (reasons.empty() ? "" : " (" + escape(reasons) + ")") + "</td></tr>\n";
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
  body += "<h2>Summary</h2>\n" + facts(in) + "<h3>Robots</h3>\n" + robots_table(in);
  body += "<h2>Timeline</h2>\n<p class=\"how\">One row per robot. A framed bar is one execution of a mission, from "
          "its start to its end (blue frame: completed, red: given back); inside it, blue is travel, orange a task "
          "step such as a pick-up or a picture, green charging. Grey is idle time. A red triangle marks a mission the "
          "robot gave back, with the reason. Hover for details.</p>\n<div class=\"chart\">" +
          c.timeline + "</div>\n";
  body += "<h2>Battery</h2>\n<p class=\"how\">Each robot's battery level over time. At or below the dashed red "
          "line a robot stops taking missions and goes charging; rises are charging at a station's spot.</p>\n"
          "<div class=\"chart\">" + c.battery + "</div>\n";
  body += "<h2>Missions and redirections</h2>\n<p class=\"how\">The original HeMuRo's four figures: who offered "
          "missions and who asked for charging; how many missions each robot completed; completions against "
          "missions given back; why missions were given back.</p>\n<div class=\"chart\">" + c.figures + "</div>\n";
  body += "<h2>Map</h2>\n<p class=\"how\">The world seen from above (north up): walls and furniture between the "
          "floor and 2 m in grey, named positions as dots, stations as green squares, each robot's driven (or "
          "flown) path in its colour from its start dot.</p>\n<div class=\"chart\">" + c.map + "</div>\n";
  body += "<h2>Missions</h2>\n" + missions_table(in);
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
