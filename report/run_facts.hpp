#pragma once
// The summary of a run's report, as it happened: missions declared and added
// during the run, how each kind ended (the added and cancelled ones named),
// the comparison with a published result only for a run like the published
// one (otherwise why not), the invariant checker's verdict, the robots' close
// calls and waits for places.

#include "report/run_report.hpp"
#include "report/run_story.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hemuro::report {

// Why the run cannot be set beside a published result (steered from outside, interrupted, stopped by
// its time limit or otherwise early), or nullopt when it can.
std::optional<std::string> not_comparable(const runtime::RunSummary& summary, const RunStory& story);

// "W1, W2, W3" or "W1, W2, ... and 998 more".
std::string listed(const std::vector<std::string>& names, std::size_t at_most = 20);

// The summary table.
std::string facts_html(const RunReportInput& in, const RunStory& story);

// A note above the charts when the run did not end by itself (its time limit, an interruption).
std::string stop_note_html(const RunReportInput& in, const RunStory& story);

// The invariant checker's violations, when there are any.
std::string violations_html(const history::Verdict& verdict);

} // namespace hemuro::report
