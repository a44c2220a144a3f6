#include "report/fleet_charts.hpp"

#include "report/chart_parts.hpp"
#include "report/charts.hpp"
#include "report/palette.hpp"
#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace hemuro::report {

namespace {

struct Bins {
  double end = 1.0;
  double width = 1.0;
  std::size_t n = fleet_bins;
  explicit Bins(double e) : end(std::max(e, 1.0)), width(end / static_cast<double>(fleet_bins)) {}
  double start(std::size_t i) const { return width * static_cast<double>(i); }
  // Adds [a, b) to `into`, as the share of each bin it covers.
  void add(double a, double b, std::vector<double>& into) const {
    a = std::max(a, 0.0), b = std::min(b, end);
    if (!(b > a)) return;
    const auto first = static_cast<std::size_t>(std::floor(a / width)), last = std::min(n - 1, static_cast<std::size_t>(b / width));
    for (std::size_t i = first; i <= last && i < n; ++i)
      into[i] += std::max(0.0, std::min(b, start(i) + width) - std::max(a, start(i))) / width;
  }
};

// The values at or above zero as a polygon along x: the upper edge over the lower.
std::string band(const Scale& x, const Scale& y, const Bins& bins, const std::vector<double>& lower, const std::vector<double>& upper) {
  std::string points;
  for (std::size_t i = 0; i < bins.n; ++i)
    points += num(x(bins.start(i) + bins.width / 2)) + "," + num(y(upper[i])) + " ";
  for (std::size_t i = bins.n; i-- > 0;) points += num(x(bins.start(i) + bins.width / 2)) + "," + num(y(lower[i])) + " ";
  return points;
}

// Equal-width histogram categories for counts from 0 to max: "0", "1-2", ...
std::vector<std::string> histogram(const std::vector<double>& counts, std::vector<double>& robots_per_bin) {
  const double max = counts.empty() ? 0.0 : *std::max_element(counts.begin(), counts.end());
  const int width = std::max(1, static_cast<int>(std::ceil((max + 1) / 10.0)));
  const int bins = static_cast<int>(max) / width + 1;
  std::vector<std::string> categories;
  robots_per_bin.assign(static_cast<std::size_t>(bins), 0.0);
  for (int b = 0; b < bins; ++b)
    categories.push_back(width == 1 ? std::to_string(b) : std::to_string(b * width) + "-" + std::to_string(b * width + width - 1));
  for (double c : counts) robots_per_bin[static_cast<std::size_t>(static_cast<int>(c) / width)] += 1.0;
  return categories;
}

} // namespace

std::string activity_svg(const RunStory& story) {
  constexpr double top = 30, plot = 260;
  Svg svg(chart_width, top + plot + 50, "activity");
  const Bins bins(story.end_time);
  svg.set("data-end", num(bins.end));
  svg.set("data-bins", std::to_string(bins.n));
  std::vector<double> missions(bins.n, 0.0), charging(bins.n, 0.0), idle(bins.n, 0.0);
  for (const auto& e : story.executions) bins.add(e.start, e.end, e.kind == "mission" ? missions : charging);
  const double fleet = static_cast<double>(story.robots.size());
  for (std::size_t i = 0; i < bins.n; ++i) idle[i] = std::max(0.0, fleet - missions[i] - charging[i]);
  const Scale x{0, bins.end, label_width, chart_width - 20};
  const Scale y{0, std::max(fleet, 1.0), top + plot, top};
  for (double v : ticks(0, std::max(fleet, 1.0), 5)) {
    svg.line(x.p0, y(v), x.p1, y(v), {{"stroke", "#e5e5e5"}});
    svg.text(x.p0 - 6, y(v) + 4, num(v), {{"text-anchor", "end"}});
  }
  std::vector<double> zero(bins.n, 0.0), upto_missions = missions, upto_charging(bins.n), upto_idle(bins.n);
  for (std::size_t i = 0; i < bins.n; ++i) {
    upto_charging[i] = missions[i] + charging[i];
    upto_idle[i] = upto_charging[i] + idle[i];
  }
  svg.element("polygon", {{"class", "band"}, {"data-state", "missions"}, {"points", band(x, y, bins, zero, upto_missions)},
                          {"fill", colours::running}, {"stroke", colours::completed}, {"stroke-width", "0.5"}});
  svg.element("polygon", {{"class", "band"}, {"data-state", "charging"}, {"points", band(x, y, bins, upto_missions, upto_charging)},
                          {"fill", colours::charging}});
  svg.element("polygon", {{"class", "band"}, {"data-state", "idle"}, {"points", band(x, y, bins, upto_charging, upto_idle)},
                          {"fill", colours::idle}, {"stroke", "#bdbdbd"}, {"stroke-width", "0.5"}});
  // A transparent column per bin, with what it holds, for hovering and for scripts.
  for (std::size_t i = 0; i < bins.n; ++i) {
    svg.open("g", {{"class", "bin"}, {"data-t", num(bins.start(i))}, {"data-missions", num(missions[i])},
                   {"data-charging", num(charging[i])}, {"data-idle", num(idle[i])}});
    svg.title(num(bins.start(i)) + " to " + num(bins.start(i) + bins.width) + " s: " + num(missions[i]) + " on a mission, " +
              num(charging[i]) + " charging, " + num(idle[i]) + " idle (robots, on average)");
    svg.rect(x(bins.start(i)), top, x(bins.start(i) + bins.width) - x(bins.start(i)), plot, {{"fill", "transparent"}});
    svg.close("g");
  }
  legend(svg, label_width, 16, {{"on a mission", colours::running}, {"charging (trip and spot)", colours::charging},
                                {"idle", colours::idle}});
  time_axis(svg, x, top + plot, bins.end);
  return svg.str();
}

std::string battery_bands_svg(const RunStory& story, double low_threshold) {
  constexpr double top = 30, plot = 260;
  Svg svg(chart_width, top + plot + 50, "battery fleet");
  const Bins bins(story.end_time);
  svg.set("data-end", num(bins.end));
  const Scale x{0, bins.end, label_width, chart_width - 20};
  const Scale y{0, 100, top + plot, top};
  battery_grid(svg, x, y, low_threshold);
  // Each robot's level at the middle of every bin (its last sample by then), grouped by model.
  std::map<std::string, std::vector<std::vector<double>>> levels;  // model -> bin -> levels
  std::map<std::string, std::size_t> robots_of, first_robot;
  for (std::size_t r = 0; r < story.robots.size(); ++r) {
    const auto& robot = story.robots[r];
    auto& per_bin = levels[robot.model];
    if (per_bin.empty()) per_bin.resize(bins.n), first_robot[robot.model] = r;
    ++robots_of[robot.model];
    std::size_t k = 0;
    for (std::size_t i = 0; i < bins.n && !robot.battery.empty(); ++i) {
      const double t = bins.start(i) + bins.width / 2;
      while (k + 1 < robot.battery.size() && robot.battery[k + 1].time <= t) ++k;
      per_bin[i].push_back(robot.battery[k].value);
    }
  }
  std::vector<std::pair<std::string, std::string>> entries;
  for (auto& [model, per_bin] : levels) {
    const std::string colour = colours::robot(first_robot[model]);
    std::vector<double> lo(bins.n, 0.0), hi(bins.n, 0.0), median(bins.n, 0.0);
    for (std::size_t i = 0; i < bins.n; ++i) {
      auto& v = per_bin[i];
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      lo[i] = v.front(), hi[i] = v.back(), median[i] = v[v.size() / 2];
    }
    std::string line;
    for (std::size_t i = 0; i < bins.n; ++i) line += num(x(bins.start(i) + bins.width / 2)) + "," + num(y(median[i])) + " ";
    svg.open("g", {{"class", "model"}, {"data-model", model}, {"data-robots", std::to_string(robots_of[model])}});
    svg.element("polygon", {{"class", "range"}, {"points", band(x, y, bins, lo, hi)}, {"fill", colour}, {"fill-opacity", "0.2"}});
    svg.open("polyline", {{"class", "median"}, {"points", line}, {"fill", "none"}, {"stroke", colour}, {"stroke-width", "2"}});
    svg.title(model + ": the median battery of its " + std::to_string(robots_of[model]) + " robots, shaded from the lowest to the highest");
    svg.close("polyline");
    svg.close("g");
    entries.emplace_back(model + " (" + std::to_string(robots_of[model]) + ")", colour);
  }
  legend(svg, label_width, 16, entries);
  time_axis(svg, x, top + plot, bins.end);
  return svg.str();
}

std::string fleet_figures_svg(const RunStory& story, const runtime::RunResult& result) {
  std::map<std::string, double> offered;
  for (const auto& m : result.missions) offered[m.owner] += 1;
  BarPanel a{"owners", "Missions offered per owner", {}, {{"missions offered", {}, colours::running}}};
  for (const auto& [owner, n] : offered) {
    a.categories.push_back(owner);
    a.series[0].values.push_back(n);
  }
  std::unordered_map<std::string, double> given_back;
  for (const auto& r : story.redirections) given_back[r.robot] += 1;
  std::vector<double> completed, redirected;
  for (const auto& r : story.robots) {
    const auto it = result.summary.robots.find(r.name);
    completed.push_back(it == result.summary.robots.end() ? 0.0 : static_cast<double>(it->second.missions_completed));
    redirected.push_back(given_back.count(r.name) ? given_back.at(r.name) : 0.0);
  }
  BarPanel b{"completions", "Robots by missions completed", {}, {{"robots", {}, colours::completed}}};
  b.categories = histogram(completed, b.series[0].values);
  BarPanel c{"redirections", "Robots by missions given back", {}, {{"robots", {}, colours::given_back}}};
  c.categories = histogram(redirected, c.series[0].values);
  return four_panels_svg(a, b, c, reasons_panel(result.summary));
}

} // namespace hemuro::report
