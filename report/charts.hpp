#pragma once
// The charts of a run's report, each an SVG document (also written as a file
// of its own). Elements carry classes and data- attributes naming what they
// show, so that a test (or a user's script) can read the data back:
//   timeline: svg[data-end][data-stopped] (where the axis ends: the last thing a robot or a mission
//             did; when the run stopped), g.execution[data-robot][data-mission][data-kind] (.completed;
//             .own.charging: a trip to charge), its rect.step[data-kind], rect.charging,
//             g.redirection[data-reason], g.near-miss[data-robot][data-other], g.place-wait[data-place]
//   battery:  svg[data-end], polyline.battery-series[data-robot], line.threshold
//   figures:  g.panel[data-panel] with rect.bar[data-category][data-series][data-value]
//   map:      polyline.path[data-robot] (or, for a large fleet, g.density[data-cells][data-most] with
//             path.density[data-level][data-cells], one per shade), g.position[data-name],
//             path.geometry, g.frame[data-x0][data-y1][data-ppm] (world metres to pixels)

#include "config/scenario.hpp"
#include "physics/static_world.hpp"
#include "report/run_story.hpp"
#include "runtime/run.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hemuro::report {

// Per robot over time: each execution with its travel, task and charge steps,
// charging at a spot, idle time between, redirections marked with their reason.
std::string timeline_svg(const RunStory& story);

// Battery level per robot over time, with the low-battery threshold.
std::string battery_svg(const RunStory& story, double low_threshold);

// The original's figure: missions offered and charging requests per agent,
// completions per robot, completed vs redirected per robot, redirection reasons.
std::string figures_svg(const RunStory& story, const runtime::RunResult& result);

// Top-down map: the world's geometry projected to the floor, the named
// positions and stations, each robot's driven path: as a line in its colour, or
// (for a large fleet) as the cells of the map the fleet drove through, darker the
// more often.
enum class PathStyle : std::uint8_t { lines, density };
std::string map_svg(const RunStory& story, const physics::StaticWorld& world, const config::Scenario& scenario,
                    PathStyle style = PathStyle::lines);

// A bar chart panel: categories along x, one bar per series in each.
struct BarSeries {
  std::string name;
  std::vector<double> values;  // one per category
  std::string colour;          // "" : series_colour of its place
};
struct BarPanel {
  std::string id;              // data-panel
  std::string title;
  std::vector<std::string> categories;
  std::vector<BarSeries> series;
};
class Svg;
void draw_bar_panel(Svg& svg, double x, double y, double width, double height, const BarPanel& panel);

// The redirections by reason, from the summary ("none" when there were none).
BarPanel reasons_panel(const runtime::RunSummary& summary);
// Four panels, two by two, as the original's figure.
std::string four_panels_svg(const BarPanel& a, const BarPanel& b, const BarPanel& c, const BarPanel& d);

} // namespace hemuro::report
