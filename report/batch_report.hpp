#pragma once
// A batch's report: report.html with makespan against each scenario's configurations (min / median /
// max over the seeds, one series per allocator) beside the published results where the configuration
// has one, and the configurations' table; its size depends on the configurations, not on the runs.
// The runs, each with a link to its own report, are on runs.html, runs-2.html, ... (runs_per_page to
// a page). The chart is also written as makespan.svg, the table as summary.md.

#include "runtime/batch.hpp"
#include "runtime/batch_table.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::report {

inline constexpr std::size_t runs_per_page = 1000;

// What the facts table at the top says.
struct BatchFacts {
  std::size_t runs = 0;
  std::size_t shards = 1;         // > 1: merged; the times and loads are the longest shard's
  unsigned jobs = 0;
  double prepare_wall_s = 0.0, wall_s = 0.0;
  std::size_t world_loads = 0, urdf_loads = 0;
  std::size_t made = 0, resumed = 0;
};
BatchFacts facts_of(const runtime::BatchResult& batch);

// Chart elements: g.configuration[data-scenario][data-label][data-series] holding
// line.range (min to max), circle.median, and g.reference[data-value] for a published result.
std::string makespan_svg(const std::vector<runtime::BatchConfiguration>& configurations);

std::string batch_report_html(const BatchFacts& facts, const std::vector<runtime::BatchConfiguration>& configurations,
                              const std::string& section = {});

// A Markdown table of the configurations, one column per allocator (median
// and min-max over the seeds), beside the published result: `summary.md`.
std::string configurations_markdown(const std::vector<runtime::BatchConfiguration>& configurations);

// runs.html, runs-2.html, ...: table.runs with a tr.run per run; returns the number of pages.
std::size_t write_runs_pages(const std::filesystem::path& dir, const runtime::RecordSource& records, std::size_t total);

// Writes report.html, makespan.svg, summary.md and the runs' pages into `dir` (the batch's folder; run
// folders are relative to it), in two passes over the records. `section`, HTML, goes into report.html
// after the batch's facts (compare_report.hpp's table). Returns the configurations.
std::vector<runtime::BatchConfiguration> write_batch_report(const std::filesystem::path& dir, const BatchFacts& facts,
                                                          const runtime::RecordSource& records,
                                                          const std::string& section = {});

} // namespace hemuro::report
