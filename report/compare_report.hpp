#pragma once
// `hemuro compare`'s outputs: the batch's report.html with a section of the allocators beside
// the exact baseline (the table the command prints), and the same table as compare.md.

#include "report/batch_report.hpp"
#include "runtime/compare.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::report {

// What the comparison shows: the rows and the baseline they are measured against.
struct Comparison {
  std::vector<runtime::CompareRow> rows;
  runtime::Baseline baseline;
};

// A Markdown table, one row per allocator, and a line on the baseline.
std::string compare_markdown(const Comparison& comparison);

// The section of report.html: table.compare with tr.allocator[data-allocator] rows.
std::string compare_html(const Comparison& comparison);

// Writes report.html (the batch's, with the section), makespan.svg, summary.md, the runs' pages and
// compare.md into `dir`.
void write_compare_report(const std::filesystem::path& dir, const Comparison& comparison, const BatchFacts& facts,
                          const runtime::RecordSource& records);

} // namespace hemuro::report
