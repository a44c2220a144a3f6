#pragma once
// A batch's report.html: makespan against each scenario's configurations
// (min / median / max over the seeds, one series per allocator), beside the
// published results where the configuration has one, and a link to every
// run's own report. The chart is also written as makespan.svg.

#include "runtime/batch.hpp"

#include <filesystem>
#include <string>

namespace hemuro::report {

// Chart elements: g.configuration[data-scenario][data-label][data-series] holding
// line.range (min to max), circle.median, and g.reference[data-value] for a published result.
std::string makespan_svg(const runtime::BatchResult& batch);

std::string batch_report_html(const runtime::BatchResult& batch);

// A Markdown table of the configurations, one column per allocator (median
// and min-max over the seeds), beside the published result: `summary.md`.
std::string configurations_markdown(const runtime::BatchResult& batch);

// Writes report.html, makespan.svg and summary.md into `dir` (the batch's folder; run folders are relative to it).
// `section`, HTML, goes into report.html after the batch's facts (compare_report.hpp's table).
void write_batch_report(const std::filesystem::path& dir, const runtime::BatchResult& batch,
                        const std::string& section = {});

} // namespace hemuro::report
