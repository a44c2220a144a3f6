#include "report/compare_report.hpp"

#include "report/batch_report.hpp"
#include "report/html.hpp"
#include "report/svg.hpp"

#include <cmath>

namespace hemuro::report {
namespace {

std::string baseline_text(const Comparison& r) {
  const auto& e = r.baseline.exact;
  if (e.optimal) return "optimum " + num(e.best.makespan) + " s (proven)";
  return "best schedule " + num(e.best.makespan) + " s, proven lower bound " + num(e.lower_bound) + " s (time limit)";
}

std::string percent(double share) { return num(std::round(1000.0 * share) / 10.0) + " %"; }

} // namespace

std::string compare_markdown(const Comparison& r) {
  std::string out = "Exact baseline (MILP of the missions with approaches and charging): " + baseline_text(r) + "\n\n";
  out += "| allocator | runs complete | makespan median [min, max] [s] | energy median [%] | idle share | "
         "redirections per run | messages | gap to the baseline |\n| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& row : r.rows)
    out += "| " + row.allocator + " | " + std::to_string(row.complete_runs) + "/" + std::to_string(row.runs) + " | " +
           num(row.makespan_median) + " [" + num(row.makespan_min) + ", " + num(row.makespan_max) + "] | " +
           num(row.energy_median) + " | " + percent(row.idle_share) + " | " + num(row.redirections) + " | " +
           num(std::round(row.messages_median)) + " | " + num(row.gap) + "x |\n";
  return out;
}

std::string compare_html(const Comparison& r) {
  std::string body = "<h2>Allocators beside the exact baseline</h2>\n<p class=\"how\">The baseline is the MILP of "
                     "this scenario's missions: planned path lengths at the robots' top speeds, each mission reached "
                     "from the robot's start or the end of another of its missions, and the charging a robot's drain "
                     "forces; auctions, waiting and detours to the stations left out, so no run is shorter. " +
                     escape(baseline_text(r)) + ". The gap is the median makespan over it.</p>\n";
  body += "<table class=\"compare\">\n<tr><th>allocator</th><th>runs complete</th><th>min [s]</th><th>median [s]</th>"
          "<th>max [s]</th><th>energy [%]</th><th>idle</th><th>redirections per run</th><th>messages</th>"
          "<th>gap</th></tr>\n";
  for (const auto& row : r.rows)
    body += "<tr class=\"allocator\" data-allocator=\"" + escape(row.allocator) + "\"><td>" + escape(row.allocator) +
            "</td><td class=\"n\">" + std::to_string(row.complete_runs) + " / " + std::to_string(row.runs) +
            "</td><td class=\"n\">" + num(row.makespan_min) + "</td><td class=\"n\">" + num(row.makespan_median) +
            "</td><td class=\"n\">" + num(row.makespan_max) + "</td><td class=\"n\">" + num(row.energy_median) +
            "</td><td class=\"n\">" + percent(row.idle_share) + "</td><td class=\"n\">" + num(row.redirections) +
            "</td><td class=\"n\">" + num(std::round(row.messages_median)) + "</td><td class=\"n\">" + num(row.gap) +
            "x</td></tr>\n";
  body += "</table>\n";
  return body;
}

void write_compare_report(const std::filesystem::path& dir, const Comparison& comparison, const BatchFacts& facts,
                          const runtime::RecordSource& records) {
  write_batch_report(dir, facts, records, compare_html(comparison));
  write_file(dir / "compare.md", compare_markdown(comparison));
}

} // namespace hemuro::report
