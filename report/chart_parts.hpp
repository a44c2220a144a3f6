#pragma once
// What the charts of a run share (report/charts.hpp, report/fleet_charts.hpp): their width, the
// time axis, legends.

#include "report/svg.hpp"

#include <string>
#include <utility>
#include <vector>

namespace hemuro::report {

inline constexpr double chart_width = 960;   // [px]
inline constexpr double label_width = 110;   // [px] left of the plot

// Along y, from x.p0 to x.p1: ticks from 0 to `end` and "simulated time [s]".
void time_axis(Svg& svg, const Scale& x, double y, double end);

// A battery chart's lines every 20 % and its dashed red low threshold (line.threshold).
void battery_grid(Svg& svg, const Scale& x, const Scale& y, double low_threshold);

// Coloured squares with their labels, left to right from (x, y).
void legend(Svg& svg, double x, double y, const std::vector<std::pair<std::string, std::string>>& entries);

} // namespace hemuro::report
