#pragma once
// A run's report.html: one self-contained page (no network) with what the
// run did, in charts (also written as SVG files beside it) and tables. A run of
// more than detail_robots robots or detail_missions missions gets the fleet's
// aggregate instead of a row or line per robot (report/fleet_charts.hpp), the
// missions that did not complete in its table (every one is in missions.csv),
// and a page per robot with its detail (report/robot_pages.hpp), so that the
// report opens in seconds at any size.

#include "config/scenario.hpp"
#include "history/event.hpp"
#include "physics/static_world.hpp"
#include "runtime/run.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::report {

struct RunReportInput {
  const config::Scenario& scenario;
  const runtime::RunResult& result;
  const history::History& history;     // empty when the run recorded none
  const physics::StaticWorld& world;
};

inline constexpr std::size_t detail_robots = 24;
inline constexpr std::size_t detail_missions = 500;
inline constexpr std::size_t aggregate_mission_rows = 500;  // missions not completed, listed at most

// Whether the run's report is the fleet's aggregate, with a page per robot.
bool aggregate_report(const RunReportInput& input);

// `pages`: the robots' pages, as write_run_report links them (an aggregate report only).
std::string run_report_html(const RunReportInput& input, const std::vector<std::string>& pages = {});

// Writes report.html, timeline.svg (an aggregate: the fleet's activity), battery.svg, figures.svg and
// map.svg into `dir`; for an aggregate report, also robots/NNNN_<name>.html.
void write_run_report(const std::filesystem::path& dir, const RunReportInput& input);

} // namespace hemuro::report
