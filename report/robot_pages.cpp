#include "report/robot_pages.hpp"

#include "report/charts.hpp"
#include "report/html.hpp"
#include "report/run_tables.hpp"
#include "report/svg.hpp"

#include <cctype>
#include <cstdio>
#include <unordered_map>

namespace hemuro::report {

std::string robot_page_path(std::size_t index, const std::string& robot) {
  char number[16];
  std::snprintf(number, sizeof number, "%04zu_", index);
  std::string name;
  for (char c : robot) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_';
  return "robots/" + std::string(number) + name.substr(0, 80) + ".html";
}

std::vector<RunStory> stories_by_robot(const RunStory& story) {
  std::vector<RunStory> out(story.robots.size());
  std::unordered_map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < story.robots.size(); ++i) {
    RunStory& s = out[i];
    s.from_history = story.from_history;
    s.end_time = story.end_time;
    s.stopped_at = story.stopped_at;
    s.robots = {story.robots[i]};
    at[story.robots[i].name] = i;
    if (const auto it = story.charging_requests.find(story.robots[i].name); it != story.charging_requests.end())
      s.charging_requests[it->first] = it->second;
  }
  auto of = [&](const std::string& robot) -> RunStory* {
    const auto it = at.find(robot);
    return it == at.end() ? nullptr : &out[it->second];
  };
  for (const auto& e : story.executions)
    if (auto* s = of(e.robot)) s->executions.push_back(e);
  for (const auto& c : story.charging)
    if (auto* s = of(c.robot)) s->charging.push_back(c);
  for (const auto& r : story.redirections)
    if (auto* s = of(r.robot)) s->redirections.push_back(r);
  for (const auto& n : story.near_misses)
    if (auto* s = of(n.robot)) s->near_misses.push_back(n);
  for (const auto& w : story.place_waits)
    if (auto* s = of(w.robot)) s->place_waits.push_back(w);
  return out;
}

std::string robot_page_html(const RunReportInput& in, const RunStory& one,
                            const std::vector<const history::MissionRow*>& missions) {
  const auto& robot = one.robots.front();
  const auto& s = in.result.summary;
  const auto figures = s.robots.count(robot.name) ? s.robots.at(robot.name) : runtime::RobotFigures{};
  std::size_t trips = 0;
  for (const auto& e : one.executions) trips += e.kind == "charging";
  std::string body = "<p class=\"how\"><a href=\"../report.html\">The run's report</a> (" + escape(s.scenario) + ", seed " +
                     std::to_string(s.seed) + "). All times are simulated seconds from the start of the run.</p>\n";
  body += "<h1>" + escape(robot.name) + " (" + escape(robot.model) + ")</h1>\n<table class=\"facts\">\n";
  body += row("missions completed", std::to_string(figures.missions_completed));
  body += row("missions given back", std::to_string(one.redirections.size()));
  body += row("trips to charge", std::to_string(trips) + " (" + std::to_string(one.charging.size()) + " times docked)");
  body += row("distance", num(figures.distance_m) + " m");
  body += row("battery at end", figures.battery_end < 0 ? "unknown" : num(figures.battery_end) + " %");
  body += row("status at end", figures.status_end);
  body += row("near misses, waits for a place", std::to_string(one.near_misses.size()) + ", " + std::to_string(one.place_waits.size()));
  body += "</table>\n<h2>Timeline</h2>\n<div class=\"chart\">" + timeline_svg(one) + "</div>\n";
  body += "<h2>Battery</h2>\n<div class=\"chart\">" + battery_svg(one, in.scenario.battery.low_threshold) + "</div>\n";
  body += "<h2>Missions it ran last</h2>\n" + missions_table_html(missions, one);
  return page("hemuro: " + robot.name + " in " + s.scenario, body);
}

std::vector<std::string> write_robot_pages(const std::filesystem::path& dir, const RunReportInput& in, const RunStory& story) {
  std::vector<std::string> paths;
  const auto stories = stories_by_robot(story);
  std::unordered_map<std::string, std::vector<const history::MissionRow*>> ran;
  for (const auto& m : in.result.missions) ran[m.executor].push_back(&m);
  std::filesystem::create_directories(dir / "robots");
  for (std::size_t i = 0; i < stories.size(); ++i) {
    const std::string& name = stories[i].robots.front().name;
    paths.push_back(robot_page_path(i, name));
    write_file(dir / paths.back(), robot_page_html(in, stories[i], ran[name]));
  }
  return paths;
}

} // namespace hemuro::report
