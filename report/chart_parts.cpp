#include "report/chart_parts.hpp"

#include "report/palette.hpp"

namespace hemuro::report {

void time_axis(Svg& svg, const Scale& x, double y, double end) {
  svg.line(x.p0, y, x.p1, y, {{"stroke", "#444"}});
  for (double t : ticks(0, end, 10)) {
    svg.line(x(t), y, x(t), y + 4, {{"stroke", "#444"}});
    svg.text(x(t), y + 16, num(t), {{"text-anchor", "middle"}});
  }
  svg.text((x.p0 + x.p1) / 2, y + 32, "simulated time [s]", {{"text-anchor", "middle"}});
}

void battery_grid(Svg& svg, const Scale& x, const Scale& y, double low_threshold) {
  for (double v : ticks(0, 100, 5)) {
    svg.line(x.p0, y(v), x.p1, y(v), {{"stroke", "#e5e5e5"}});
    svg.text(x.p0 - 6, y(v) + 4, num(v) + " %", {{"text-anchor", "end"}});
  }
  svg.line(x.p0, y(low_threshold), x.p1, y(low_threshold),
           {{"class", "threshold"}, {"stroke", colours::given_back}, {"stroke-dasharray", "6 4"}});
  svg.text(x.p1, y(low_threshold) - 4, num(low_threshold) + " % threshold: go charging",
           {{"text-anchor", "end"}, {"fill", colours::given_back}});
}

void legend(Svg& svg, double x, double y, const std::vector<std::pair<std::string, std::string>>& entries) {
  for (const auto& [label, colour] : entries) {
    svg.rect(x, y - 9, 12, 10, {{"fill", colour}});
    svg.text(x + 16, y, label);
    x += 26 + 7.0 * static_cast<double>(label.size());
  }
}

} // namespace hemuro::report
