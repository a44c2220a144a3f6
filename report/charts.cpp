#include "report/charts.hpp"

#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hemuro::report {

namespace {

constexpr double chart_width = 960;
constexpr double label_width = 110;

std::string step_colour(const std::string& kind) {
  if (kind == "travel") return "#6baed6";
  if (kind == "task") return "#fd8d3c";
  if (kind == "charge") return "#74c476";
  return "#bdbdbd";
}

std::size_t robot_index(const RunStory& story, const std::string& robot) {
  for (std::size_t i = 0; i < story.robots.size(); ++i)
    if (story.robots[i].name == robot) return i;
  return story.robots.size();
}

void time_axis(Svg& svg, const Scale& x, double y, double end) {
  svg.line(x.p0, y, x.p1, y, {{"stroke", "#444"}});
  for (double t : ticks(0, end, 10)) {
    svg.line(x(t), y, x(t), y + 4, {{"stroke", "#444"}});
    svg.text(x(t), y + 16, num(t), {{"text-anchor", "middle"}});
  }
  svg.text((x.p0 + x.p1) / 2, y + 32, "simulated time [s]", {{"text-anchor", "middle"}});
}

void legend(Svg& svg, double x, double y, const std::vector<std::pair<std::string, std::string>>& entries) {
  for (const auto& [label, colour] : entries) {
    svg.rect(x, y - 9, 12, 10, {{"fill", colour}});
    svg.text(x + 16, y, label);
    x += 26 + 7.0 * static_cast<double>(label.size());
  }
}

} // namespace

std::string timeline_svg(const RunStory& story) {
  constexpr double row = 36, top = 30;
  const double height = top + row * static_cast<double>(story.robots.size()) + 50;
  Svg svg(chart_width, height, "timeline");
  const double end = std::max(story.end_time, 1.0);
  const Scale x{0, end, label_width, chart_width - 20};
  legend(svg, label_width, 16,
         {{"travel", step_colour("travel")}, {"task step", step_colour("task")}, {"charging", step_colour("charge")},
          {"mission (steps not recorded)", "#9ecae1"}, {"idle", "#f3f3f3"}, {"redirected", "#d62728"}});
  for (std::size_t i = 0; i < story.robots.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    svg.text(8, y + row / 2 + 4, story.robots[i].name, {{"font-weight", "bold"}});
    svg.rect(x.p0, y + 4, x.p1 - x.p0, row - 8, {{"fill", "#f3f3f3"}, {"class", "idle"}});
  }
  for (const auto& e : story.executions) {
    const std::size_t i = robot_index(story, e.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 6, h = row - 12;
    svg.open("g", {{"class", e.completed ? "execution completed" : "execution"}, {"data-robot", e.robot},
                   {"data-mission", e.mission}});
    svg.title(e.mission + " by " + e.robot + ": " + num(e.start) + " to " + num(e.end) + " s, " +
              (e.completed ? "completed" : e.outcome.empty() ? "ended" : e.outcome));
    svg.rect(x(e.start), y, x(e.end) - x(e.start), h,
             {{"fill", e.steps.empty() ? "#9ecae1" : "none"}, {"stroke", e.completed ? "#08519c" : "#d62728"},
              {"stroke-width", "1"}});
    for (const auto& s : e.steps)
      svg.rect(x(s.start), y + 1, x(s.end) - x(s.start), h - 2,
               {{"class", "step"}, {"data-kind", s.kind}, {"fill", step_colour(s.kind)}});
    if (x(e.end) - x(e.start) > 8.0 * static_cast<double>(e.mission.size()))
      svg.text((x(e.start) + x(e.end)) / 2, y + h / 2 + 4, e.mission, {{"text-anchor", "middle"}, {"font-size", "10"}});
    svg.close("g");
  }
  for (const auto& c : story.charging) {
    const std::size_t i = robot_index(story, c.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 6;
    svg.open("g", {{"class", "charging-session"}, {"data-robot", c.robot}});
    svg.title(c.robot + " charging at " + c.spot + ": " + num(c.start) + " to " + num(c.end) + " s");
    svg.rect(x(c.start), y, x(c.end) - x(c.start), row - 12,
             {{"class", "charging"}, {"fill", step_colour("charge")}, {"stroke", "#238b45"}});
    svg.close("g");
  }
  for (const auto& r : story.redirections) {
    const std::size_t i = robot_index(story, r.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 2, px = x(r.time);
    svg.open("g", {{"class", "redirection"}, {"data-robot", r.robot}, {"data-reason", r.reason}});
    svg.title(r.mission + " redirected by " + r.robot + " at " + num(r.time) + " s: " + r.reason);
    svg.element("path", {{"d", "M" + num(px - 5) + " " + num(y) + " L" + num(px + 5) + " " + num(y) + " L" + num(px) +
                                   " " + num(y + 8) + " Z"},
                         {"fill", "#d62728"}});
    svg.text(px + 6, y + 7, r.reason, {{"font-size", "9"}, {"fill", "#d62728"}});
    svg.close("g");
  }
  time_axis(svg, x, top + row * static_cast<double>(story.robots.size()) + 4, end);
  return svg.str();
}

std::string battery_svg(const RunStory& story, double low_threshold) {
  constexpr double top = 30, plot = 260;
  Svg svg(chart_width, top + plot + 50, "battery");
  const double end = std::max(story.end_time, 1.0);
  const Scale x{0, end, label_width, chart_width - 20};
  const Scale y{0, 100, top + plot, top};
  for (double v : ticks(0, 100, 5)) {
    svg.line(x.p0, y(v), x.p1, y(v), {{"stroke", "#e5e5e5"}});
    svg.text(x.p0 - 6, y(v) + 4, num(v) + " %", {{"text-anchor", "end"}});
  }
  svg.line(x.p0, y(low_threshold), x.p1, y(low_threshold),
           {{"class", "threshold"}, {"stroke", "#d62728"}, {"stroke-dasharray", "6 4"}});
  svg.text(x.p1, y(low_threshold) - 4, num(low_threshold) + " % threshold: go charging",
           {{"text-anchor", "end"}, {"fill", "#d62728"}});
  std::vector<std::pair<std::string, std::string>> entries;
  for (std::size_t i = 0; i < story.robots.size(); ++i) {
    const auto& r = story.robots[i];
    entries.emplace_back(r.name, series_colour(i));
    if (r.battery.size() < 2) continue;
    std::string points;
    for (const auto& s : r.battery) points += num(x(s.time)) + "," + num(y(s.value)) + " ";
    // Held at its last level to the end of the run.
    points += num(x(end)) + "," + num(y(r.battery.back().value));
    svg.open("polyline", {{"class", "battery-series"}, {"data-robot", r.name}, {"points", points}, {"fill", "none"},
                          {"stroke", series_colour(i)}, {"stroke-width", "2"}});
    svg.title(r.name + ": battery [%]");
    svg.close("polyline");
  }
  legend(svg, label_width, 16, entries);
  time_axis(svg, x, top + plot, end);
  return svg.str();
}

void draw_bar_panel(Svg& svg, double x0, double y0, double width, double height, const BarPanel& panel) {
  svg.open("g", {{"class", "panel"}, {"data-panel", panel.id}});
  svg.text(x0 + width / 2, y0 + 14, panel.title, {{"text-anchor", "middle"}, {"font-weight", "bold"}});
  const double left = x0 + 40, right = x0 + width - 10, top = y0 + 40, bottom = y0 + height - 40;
  double max_value = 1;
  for (const auto& s : panel.series)
    for (double v : s.values) max_value = std::max(max_value, v);
  const auto axis = ticks(0, max_value, 4);
  const Scale y{0, std::max(max_value, axis.back()), bottom, top};
  for (double v : axis) {
    svg.line(left, y(v), right, y(v), {{"stroke", "#e5e5e5"}});
    svg.text(left - 4, y(v) + 4, num(v), {{"text-anchor", "end"}});
  }
  const double group = panel.categories.empty() ? 0 : (right - left) / static_cast<double>(panel.categories.size());
  const double bar = panel.series.empty() ? 0 : std::min(40.0, group * 0.8 / static_cast<double>(panel.series.size()));
  for (std::size_t c = 0; c < panel.categories.size(); ++c) {
    const double gx = left + group * static_cast<double>(c) + (group - bar * static_cast<double>(panel.series.size())) / 2;
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const double v = c < panel.series[s].values.size() ? panel.series[s].values[c] : 0.0;
      svg.open("g", {});
      svg.rect(gx + bar * static_cast<double>(s), y(v), bar - 2, bottom - y(v),
               {{"class", "bar"}, {"data-category", panel.categories[c]}, {"data-series", panel.series[s].name},
                {"data-value", num(v)}, {"fill", series_colour(s)}});
      svg.title(panel.series[s].name + ", " + panel.categories[c] + ": " + num(v));
      svg.close("g");
    }
    svg.text(left + group * (static_cast<double>(c) + 0.5), bottom + 16, panel.categories[c], {{"text-anchor", "middle"}});
  }
  svg.line(left, bottom, right, bottom, {{"stroke", "#444"}});
  double lx = left;
  for (std::size_t s = 0; s < panel.series.size() && panel.series.size() > 1; ++s) {
    svg.rect(lx, bottom + 26, 10, 10, {{"fill", series_colour(s)}});
    svg.text(lx + 14, bottom + 35, panel.series[s].name);
    lx += 24 + 7.0 * static_cast<double>(panel.series[s].name.size());
  }
  svg.close("g");
}

std::string figures_svg(const RunStory& story, const runtime::RunResult& result) {
  const auto& s = result.summary;
  // (a) per agent: missions offered as owner, charging requests as robot.
  std::map<std::string, double> offered;
  for (const auto& m : result.missions) offered[m.owner] += 1;
  std::vector<std::string> agents;
  for (const auto& [owner, n] : offered) agents.push_back(owner);
  for (const auto& r : story.robots)
    if (!offered.count(r.name)) agents.push_back(r.name);
  BarPanel a{"owners", "Missions offered and charging requests", agents, {{"missions offered", {}}, {"charging requests", {}}}};
  for (const auto& agent : agents) {
    a.series[0].values.push_back(offered.count(agent) ? offered.at(agent) : 0.0);
    const auto it = story.charging_requests.find(agent);
    a.series[1].values.push_back(it == story.charging_requests.end() ? 0.0 : static_cast<double>(it->second));
  }
  // (b), (c) per robot.
  std::vector<std::string> robots;
  for (const auto& r : story.robots) robots.push_back(r.name);
  BarPanel b{"completions", "Missions completed per robot", robots, {{"completed", {}}}};
  BarPanel c{"redirections", "Completed vs redirected per robot", robots, {{"completed", {}}, {"redirected", {}}}};
  for (const auto& name : robots) {
    const auto it = s.robots.find(name);
    const double done = it == s.robots.end() ? 0.0 : static_cast<double>(it->second.missions_completed);
    b.series[0].values.push_back(done);
    c.series[0].values.push_back(done);
    c.series[1].values.push_back(static_cast<double>(std::count_if(
      story.redirections.begin(), story.redirections.end(), [&](const Redirection& r) { return r.robot == name; })));
  }
  // (d) reasons, from the summary (always there).
  BarPanel d{"reasons", "Redirection reasons", {}, {{"redirections", {}}}};
  for (const auto& [reason, n] : s.reallocations_by_reason) {
    d.categories.push_back(reason);
    d.series[0].values.push_back(static_cast<double>(n));
  }
  if (d.categories.empty()) {
    d.categories.push_back("none");
    d.series[0].values.push_back(0);
  }
  constexpr double w = chart_width / 2, h = 250;
  Svg svg(chart_width, 2 * h, "figures");
  draw_bar_panel(svg, 0, 0, w, h, a);
  draw_bar_panel(svg, w, 0, w, h, b);
  draw_bar_panel(svg, 0, h, w, h, c);
  draw_bar_panel(svg, w, h, w, h, d);
  return svg.str();
}

} // namespace hemuro::report
