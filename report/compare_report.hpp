#pragma once
// `hemuro compare`'s outputs: the batch's report.html with a section of the allocators beside
// the exact baseline (the table the command prints), and the same table as compare.md.

#include "runtime/compare.hpp"

#include <filesystem>
#include <string>

namespace hemuro::report {

// A Markdown table, one row per allocator, and a line on the baseline.
std::string compare_markdown(const runtime::CompareResult& result);

// The section of report.html: table.compare with tr.allocator[data-allocator] rows.
std::string compare_html(const runtime::CompareResult& result);

// Writes report.html (the batch's, with the section), makespan.svg, summary.md and compare.md into `dir`.
void write_compare_report(const std::filesystem::path& dir, const runtime::CompareResult& result);

} // namespace hemuro::report
