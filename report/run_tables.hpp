#pragma once
// The tables of a run's report and of its robots' pages: the robots (each
// linked to its page when there are pages), and missions (the rows given, with
// where each came from and why it waited).

#include "report/run_report.hpp"
#include "report/run_story.hpp"

#include <string>
#include <vector>

namespace hemuro::report {

// `pages`: one link per robot of the scenario, in its order; empty: no links.
std::string robots_table_html(const RunReportInput& in, const std::vector<std::string>& pages = {});

std::string missions_table_html(const std::vector<const history::MissionRow*>& rows, const RunStory& story);

} // namespace hemuro::report
