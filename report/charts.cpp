#include "report/charts.hpp"

#include "report/chart_parts.hpp"
#include "report/palette.hpp"
#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hemuro::report {

namespace {

std::string step_colour(const std::string& kind) {
  if (kind == "travel") return colours::travel;
  if (kind == "task") return colours::task;
  if (kind == "charge") return colours::charging;
  return "#bdbdbd";
}

// The frame of an execution bar: how it ended, or what it was.
std::string frame_colour(const Execution& e) {
  if (e.kind == "charging") return colours::charging_frame;
  if (e.kind == "emergency") return colours::emergency;
  if (e.completed) return colours::completed;
  if (e.outcome == "running") return colours::running;
  return colours::given_back;
}

std::string label_of(const Execution& e) {
  if (e.kind == "charging") return "charging";
  if (e.kind == "emergency") return "landing";
  return e.mission;
}

std::string title_of(const Execution& e) {
  const std::string when = ": " + num(e.start) + " to " + num(e.end) + " s, ";
  if (e.kind == "charging")
    return e.robot + "'s trip to charge (request " + e.mission + ")" + when + (e.ok ? "done" : e.outcome.empty() ? "ended" : e.outcome);
  if (e.kind == "emergency") return e.robot + "'s emergency landing" + when + (e.ok ? "landed" : e.outcome);
  return e.mission + " by " + e.robot + when + (e.completed ? "completed" : e.outcome.empty() ? "ended" : e.outcome);
}

std::size_t robot_index(const RunStory& story, const std::string& robot) {
  for (std::size_t i = 0; i < story.robots.size(); ++i)
    if (story.robots[i].name == robot) return i;
  return story.robots.size();
}

std::string colour_of(const BarPanel& panel, std::size_t s) {
  return panel.series[s].colour.empty() ? series_colour(s) : panel.series[s].colour;
}

} // namespace

std::string timeline_svg(const RunStory& story) {
  constexpr double row = 36, top = 30;
  const double height = top + row * static_cast<double>(story.robots.size()) + 50;
  Svg svg(chart_width, height, "timeline");
  const double end = std::max(story.end_time, 1.0);
  svg.set("data-end", num(end));
  svg.set("data-stopped", num(story.stopped_at));
  const Scale x{0, end, label_width, chart_width - 20};
  legend(svg, label_width, 16,
         {{"travel", step_colour("travel")}, {"task step", step_colour("task")}, {"charging", colours::charging},
          {"completed", colours::completed}, {"given back", colours::given_back}, {"idle", colours::idle},
          {"waited for a place", colours::waited}, {"near miss", colours::near_miss}});
  for (std::size_t i = 0; i < story.robots.size(); ++i) {
    const double y = top + row * static_cast<double>(i);
    svg.text(8, y + row / 2 + 4, story.robots[i].name, {{"font-weight", "bold"}});
    svg.rect(x.p0, y + 4, x.p1 - x.p0, row - 8, {{"fill", colours::idle}, {"class", "idle"}});
  }
  auto row_of = [&](const std::string& robot) { return robot_index(story, robot); };
  for (const auto& e : story.executions) {
    const std::size_t i = row_of(e.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 6, h = row - 12;
    const std::string cls = e.kind != "mission" ? "execution own " + e.kind : e.completed ? "execution completed" : "execution";
    svg.open("g", {{"class", cls}, {"data-robot", e.robot}, {"data-mission", e.mission}, {"data-kind", e.kind}});
    svg.title(title_of(e));
    Attributes frame{{"fill", e.steps.empty() ? (e.kind == "charging" ? colours::charging : colours::running) : "none"},
                     {"stroke", frame_colour(e)}, {"stroke-width", "1"}};
    if (e.outcome == "running") frame.emplace_back("stroke-dasharray", "4 2");
    svg.rect(x(e.start), y, x(e.end) - x(e.start), h, frame);
    for (const auto& s : e.steps)
      svg.rect(x(s.start), y + 1, x(s.end) - x(s.start), h - 2,
               {{"class", "step"}, {"data-kind", s.kind}, {"fill", step_colour(s.kind)}});
    const std::string label = label_of(e);
    if (x(e.end) - x(e.start) > 8.0 * static_cast<double>(label.size()))
      svg.text((x(e.start) + x(e.end)) / 2, y + h / 2 + 4, label, {{"text-anchor", "middle"}, {"font-size", "10"}});
    svg.close("g");
  }
  for (const auto& c : story.charging) {
    const std::size_t i = row_of(c.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 6;
    svg.open("g", {{"class", "charging-session"}, {"data-robot", c.robot}});
    svg.title(c.robot + " charging at " + c.spot + ": " + num(c.start) + " to " + num(c.end) + " s");
    svg.rect(x(c.start), y, x(c.end) - x(c.start), row - 12,
             {{"class", "charging"}, {"fill", colours::charging}, {"stroke", colours::charging_frame}});
    svg.close("g");
  }
  for (const auto& w : story.place_waits) {
    const std::size_t i = row_of(w.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + row - 9;
    svg.open("g", {{"class", "place-wait"}, {"data-robot", w.robot}, {"data-place", w.place}});
    svg.title(w.robot + " waited " + num(w.end - w.start) + " s for " + w.place +
              (w.holder.empty() ? "" : " (held by " + w.holder + ")") + ", until " + num(w.end) + " s");
    svg.rect(x(w.start), y, std::max(1.0, x(w.end) - x(w.start)), 4, {{"fill", colours::waited}, {"stroke", "#a63603"}, {"stroke-width", "0.5"}});
    svg.close("g");
  }
  for (const auto& n : story.near_misses) {
    const std::size_t i = row_of(n.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + row - 6, px = x(n.time);
    svg.open("g", {{"class", "near-miss"}, {"data-robot", n.robot}, {"data-other", n.other}});
    svg.title("near miss of " + n.robot + " and " + n.other + " at " + num(n.time) + " s: " + num(n.distance) + " m apart" +
              (n.where.empty() ? "" : " (" + n.where + ")"));
    svg.element("path", {{"d", "M" + num(px) + " " + num(y - 5) + " L" + num(px + 4) + " " + num(y) + " L" + num(px) +
                                   " " + num(y + 5) + " L" + num(px - 4) + " " + num(y) + " Z"},
                         {"fill", colours::near_miss}});
    svg.close("g");
  }
  for (const auto& r : story.redirections) {
    const std::size_t i = row_of(r.robot);
    if (i == story.robots.size()) continue;
    const double y = top + row * static_cast<double>(i) + 2, px = x(r.time);
    svg.open("g", {{"class", "redirection"}, {"data-robot", r.robot}, {"data-reason", r.reason}});
    svg.title(r.mission + " redirected by " + r.robot + " at " + num(r.time) + " s: " + r.reason);
    svg.element("path", {{"d", "M" + num(px - 5) + " " + num(y) + " L" + num(px + 5) + " " + num(y) + " L" + num(px) +
                                   " " + num(y + 8) + " Z"},
                         {"fill", colours::given_back}});
    svg.text(px + 6, y + 7, r.reason, {{"font-size", "9"}, {"fill", colours::given_back}});
    svg.close("g");
  }
  time_axis(svg, x, top + row * static_cast<double>(story.robots.size()) + 4, end);
  return svg.str();
}

std::string battery_svg(const RunStory& story, double low_threshold) {
  constexpr double top = 30, plot = 260;
  Svg svg(chart_width, top + plot + 50, "battery");
  const double end = std::max(story.end_time, 1.0);
  svg.set("data-end", num(end));
  const Scale x{0, end, label_width, chart_width - 20};
  const Scale y{0, 100, top + plot, top};
  battery_grid(svg, x, y, low_threshold);
  std::vector<std::pair<std::string, std::string>> entries;
  std::map<std::string, std::size_t> of_model;  // robots of each model drawn so far
  for (std::size_t i = 0; i < story.robots.size(); ++i) {
    const auto& r = story.robots[i];
    entries.emplace_back(r.name, colours::robot(i));
    const std::string dashes = colours::dashes(of_model[r.model]++);
    if (r.battery.size() < 2) continue;
    std::string points;
    for (const auto& s : r.battery) {
      if (s.time > end) break;
      points += num(x(s.time)) + "," + num(y(s.value)) + " ";
    }
    // Held at its last level to the end of the chart.
    points += num(x(end)) + "," + num(y(r.battery.back().value));
    Attributes line{{"class", "battery-series"}, {"data-robot", r.name}, {"points", points}, {"fill", "none"},
                    {"stroke", colours::robot(i)}, {"stroke-width", "2"}};
    if (!dashes.empty()) line.emplace_back("stroke-dasharray", dashes);
    svg.open("polyline", line);
    svg.title(r.name + " (" + r.model + "): battery [%]");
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
                {"data-value", num(v)}, {"fill", colour_of(panel, s)}});
      svg.title(panel.series[s].name + ", " + panel.categories[c] + ": " + num(v));
      svg.close("g");
    }
    svg.text(left + group * (static_cast<double>(c) + 0.5), bottom + 16, panel.categories[c], {{"text-anchor", "middle"}});
  }
  svg.line(left, bottom, right, bottom, {{"stroke", "#444"}});
  double lx = left;
  for (std::size_t s = 0; s < panel.series.size() && panel.series.size() > 1; ++s) {
    svg.rect(lx, bottom + 26, 10, 10, {{"fill", colour_of(panel, s)}});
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
  BarPanel a{"owners", "Missions offered and charging requests", agents,
             {{"missions offered", {}, colours::running}, {"charging requests", {}, colours::charging}}};
  for (const auto& agent : agents) {
    a.series[0].values.push_back(offered.count(agent) ? offered.at(agent) : 0.0);
    const auto it = story.charging_requests.find(agent);
    a.series[1].values.push_back(it == story.charging_requests.end() ? 0.0 : static_cast<double>(it->second));
  }
  // (b), (c) per robot.
  std::vector<std::string> robots;
  for (const auto& r : story.robots) robots.push_back(r.name);
  BarPanel b{"completions", "Missions completed per robot", robots, {{"completed", {}, colours::completed}}};
  BarPanel c{"redirections", "Completed vs redirected per robot", robots,
             {{"completed", {}, colours::completed}, {"redirected", {}, colours::given_back}}};
  for (const auto& name : robots) {
    const auto it = s.robots.find(name);
    const double done = it == s.robots.end() ? 0.0 : static_cast<double>(it->second.missions_completed);
    b.series[0].values.push_back(done);
    c.series[0].values.push_back(done);
    c.series[1].values.push_back(static_cast<double>(std::count_if(
      story.redirections.begin(), story.redirections.end(), [&](const Redirection& r) { return r.robot == name; })));
  }
  // (d) reasons, from the summary (always there).
  return four_panels_svg(a, b, c, reasons_panel(s));
}

BarPanel reasons_panel(const runtime::RunSummary& summary) {
  BarPanel d{"reasons", "Redirection reasons", {}, {{"redirections", {}, colours::given_back}}};
  for (const auto& [reason, n] : summary.reallocations_by_reason) {
    d.categories.push_back(reason);
    d.series[0].values.push_back(static_cast<double>(n));
  }
  if (d.categories.empty()) {
    d.categories.push_back("none");
    d.series[0].values.push_back(0);
  }
  return d;
}

std::string four_panels_svg(const BarPanel& a, const BarPanel& b, const BarPanel& c, const BarPanel& d) {
  constexpr double w = chart_width / 2, h = 250;
  Svg svg(chart_width, 2 * h, "figures");
  draw_bar_panel(svg, 0, 0, w, h, a);
  draw_bar_panel(svg, w, 0, w, h, b);
  draw_bar_panel(svg, 0, h, w, h, c);
  draw_bar_panel(svg, w, h, w, h, d);
  return svg.str();
}

} // namespace hemuro::report
