// `hemuro compare`'s report: the allocators' table beside the baseline, in Markdown and in report.html.

#include "report/compare_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace hemuro;

namespace {

report::Comparison two_allocators(bool optimal) {
  report::Comparison r;
  r.baseline.exact.best.makespan = 400.0;
  r.baseline.exact.lower_bound = optimal ? 400.0 : 350.0;
  r.baseline.exact.optimal = optimal;
  runtime::CompareRow a;
  a.allocator = "joint";
  a.runs = 5, a.complete_runs = 5;
  a.makespan_min = 410.0, a.makespan_median = 437.5, a.makespan_max = 460.25;
  a.energy_median = 290.0, a.idle_share = 0.314, a.redirections = 1.2, a.messages_median = 12345.4;
  a.gap = 1.25;
  auto b = a;
  b.allocator = "contract_net";
  b.complete_runs = 4, b.makespan_median = 700.0, b.gap = 2.0;
  r.rows = {a, b};
  return r;
}

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST(CompareReport, TheMarkdownHasARowPerAllocatorAndNamesTheBaseline) {
  const auto md = report::compare_markdown(two_allocators(false));
  EXPECT_NE(md.find("proven lower bound 350 s"), std::string::npos) << md;
  EXPECT_NE(md.find("| joint | 5/5 | 437.5 [410, 460.25] | 290 | 31.4 % | 1.2 | 12345 | 1.25x |"), std::string::npos) << md;
  EXPECT_NE(md.find("| contract_net | 4/5 | 700 [410, 460.25]"), std::string::npos) << md;
  EXPECT_NE(report::compare_markdown(two_allocators(true)).find("optimum 400 s (proven)"), std::string::npos);
}

TEST(CompareReport, TheBatchReportCarriesTheTableAndCompareMdIsWritten) {
  const auto dir = std::filesystem::temp_directory_path() / ("hemuro_compare_report_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::vector<runtime::RunRecord> no_runs;
  report::write_compare_report(dir, two_allocators(false), {}, runtime::records_of(no_runs));
  const auto html = read(dir / "report.html");
  EXPECT_NE(html.find("<table class=\"compare\">"), std::string::npos);
  EXPECT_NE(html.find("data-allocator=\"joint\""), std::string::npos);
  EXPECT_NE(html.find("data-allocator=\"contract_net\""), std::string::npos);
  EXPECT_LT(html.find("Allocators beside the exact baseline"), html.find("<h2>Makespan</h2>"));
  EXPECT_EQ(read(dir / "compare.md"), report::compare_markdown(two_allocators(false)));
  EXPECT_TRUE(std::filesystem::exists(dir / "summary.md"));
  std::filesystem::remove_all(dir);
}
