#pragma once
// The charts of a large run's report, where one row or line per robot would be
// unreadable and slow to open (report/run_report.hpp: beyond detail_robots or
// detail_missions): the fleet over time in bins, each robot's detail on a page
// of its own (report/robot_pages.hpp). Elements carry classes and data-
// attributes as report/charts.hpp's do:
//   activity: svg[data-end][data-bins], polygon.band[data-state] (missions | charging | idle),
//             g.bin[data-t][data-missions][data-charging][data-idle] (robots on average in the bin)
//   battery:  svg[data-end], g.model[data-model][data-robots] with polygon.range (min to max)
//             and polyline.median
//   figures:  g.panel[data-panel] as figures_svg's: missions offered per owner, robots by missions
//             completed, robots by missions given back, redirection reasons

#include "report/run_story.hpp"
#include "runtime/run.hpp"

#include <string>

namespace hemuro::report {

inline constexpr std::size_t fleet_bins = 200;

// How many robots were on a mission, on a trip to charge (or docked) and idle, over time.
std::string activity_svg(const RunStory& story);

// Per robot model: the battery levels' median and range over its robots, over time.
std::string battery_bands_svg(const RunStory& story, double low_threshold);

// The original's four panels, per owner and as histograms over the robots.
std::string fleet_figures_svg(const RunStory& story, const runtime::RunResult& result);

} // namespace hemuro::report
