#pragma once
// A run's report.html: one self-contained page (no network) with what the
// run did, in charts (also written as SVG files beside it) and tables.

#include "config/scenario.hpp"
#include "history/event.hpp"
#include "physics/static_world.hpp"
#include "runtime/run.hpp"

#include <filesystem>
#include <string>

namespace hemuro::report {

struct RunReportInput {
  const config::Scenario& scenario;
  const runtime::RunResult& result;
  const history::History& history;     // empty when the run recorded none
  const physics::StaticWorld& world;
};

std::string run_report_html(const RunReportInput& input);

// Writes report.html, timeline.svg, battery.svg, figures.svg and map.svg into `dir`.
void write_run_report(const std::filesystem::path& dir, const RunReportInput& input);


} // namespace hemuro::report
