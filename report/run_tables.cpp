#include "report/run_tables.hpp"

#include "report/svg.hpp"

#include <set>

namespace hemuro::report {

namespace {

std::string seconds(double s) { return s < 0 ? "" : num(s); }

} // namespace

std::string robots_table_html(const RunReportInput& in, const std::vector<std::string>& pages) {
  std::string out = "<table class=\"robots\">\n<tr><th>robot</th><th>model</th><th>start battery</th><th>completed</th>"
                    "<th>distance [m]</th><th>battery at end</th><th>status at end</th></tr>\n";
  for (std::size_t i = 0; i < in.scenario.robots.size(); ++i) {
    const auto& r = in.scenario.robots[i];
    const auto it = in.result.summary.robots.find(r.name);
    const runtime::RobotFigures f = it == in.result.summary.robots.end() ? runtime::RobotFigures{} : it->second;
    const std::string name = i < pages.size() ? "<a href=\"" + escape(pages[i]) + "\">" + escape(r.name) + "</a>" : escape(r.name);
    out += "<tr class=\"robot\"><td>" + name + "</td><td>" + escape(r.model) + "</td><td class=\"n\">" + num(r.battery) +
           " %</td><td class=\"n\">" + std::to_string(f.missions_completed) + "</td><td class=\"n\">" +
           num(f.distance_m) + "</td><td class=\"n\">" + (f.battery_end < 0 ? "" : num(f.battery_end) + " %") +
           "</td><td>" + escape(f.status_end) + "</td></tr>\n";
  }
  return out + "</table>\n";
}

std::string missions_table_html(const std::vector<const history::MissionRow*>& rows, const RunStory& story) {
  std::string out = "<table class=\"missions\">\n<tr><th>mission</th><th>task</th><th>owner</th><th>executor</th>"
                    "<th>offered [s]</th><th>started [s]</th><th>finished [s]</th><th>deadline [s]</th>"
                    "<th>estimated [s]</th><th>actual [s]</th><th>status</th><th>auctions</th><th>redirections</th>"
                    "<th>why it waited</th></tr>\n";
  const std::set<std::string> added(story.added.begin(), story.added.end());
  for (const auto* row : rows) {
    const auto& m = *row;
    std::string reasons;
    for (const auto& r : m.reasons) reasons += (reasons.empty() ? "" : ", ") + r;
    const auto waited = story.waiting.find(m.id);
    const bool was_added = added.count(m.id) > 0;
    out += "<tr class=\"mission\" data-status=\"" + escape(m.status) + "\" data-source=\"" +
           (was_added ? "added" : "declared") + "\"><td>" + escape(m.id) + (was_added ? " (added)" : "") + "</td><td>" +
           escape(m.task) + "</td><td>" + escape(m.owner) + "</td><td>" + escape(m.executor) + "</td><td class=\"n\">" +
           seconds(m.offered) + "</td><td class=\"n\">" + seconds(m.started) + "</td><td class=\"n\">" +
           seconds(m.finished) + "</td><td class=\"n\">" + num(m.deadline) + "</td><td class=\"n\">" +
           (m.allocated >= 0 ? num(m.estimated) : "") + "</td><td class=\"n\">" + seconds(m.actual) + "</td><td>" +
           escape(m.status) + "</td><td class=\"n\">" + std::to_string(m.auctions) + "</td><td>" +
           std::to_string(m.reallocations) + (reasons.empty() ? "" : " (" + escape(reasons) + ")") + "</td>" +
           (waited == story.waiting.end()
              ? std::string("<td></td>")
              : "<td class=\"waited\" data-rounds=\"" + std::to_string(waited->second.rounds) + "\">" +
                  escape(describe(waited->second)) + " (at " + num(waited->second.time) + " s, " +
                  std::to_string(waited->second.rounds) + " rounds without a bid)</td>") +
           "</tr>\n";
  }
  return out + "</table>\n";
}


} // namespace hemuro::report
