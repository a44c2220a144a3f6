#include "report/run_facts.hpp"

#include "config/reference_results.hpp"
#include "history/figures.hpp"
#include "report/html.hpp"
#include "report/svg.hpp"

#include <algorithm>
#include <map>

namespace hemuro::report {

namespace {

std::string count(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string missions_line(const runtime::RunSummary& s, const RunStory& story) {
  const std::size_t booked = s.missions_declared + story.added.size();
  std::string out = count(booked, "mission booked", "missions booked") + ": " + std::to_string(s.missions_declared) +
                    " declared";
  if (!story.added.empty()) out += ", " + std::to_string(story.added.size()) + " added during the run";
  out += "; " + std::to_string(s.missions_completed) + " completed, " + std::to_string(s.missions_cancelled) +
         " cancelled, " + std::to_string(s.missions_failed) + " failed, " + std::to_string(s.missions_lost) + " lost, " +
         std::to_string(s.missions_unfinished) + " unfinished (" + s.end_reason + ")";
  return out;
}

std::string verdict_line(const history::Verdict& v) {
  if (v.ok())
    return "all hold (" + std::to_string(history::invariant_names().size()) + " invariants; " +
           count(v.missions, "mission", "missions") + ", " + count(v.events, "event", "events") + " checked)";
  std::map<std::string, std::size_t> by;
  for (const auto& x : v.violations) ++by[x.invariant];
  std::string out = "VIOLATED: ";
  bool first = true;
  for (const auto& [name, n] : by) (out += first ? "" : ", ") += name + " " + std::to_string(n), first = false;
  return out + " (listed below)";
}

std::string near_miss_line(const RunStory& story) {
  if (story.near_misses.empty()) return "none";
  std::map<std::string, std::size_t> where;
  double closest = story.near_misses.front().distance;
  for (const auto& n : story.near_misses) {
    ++where[n.where.empty() ? "unknown" : n.where];
    closest = std::min(closest, n.distance);
  }
  std::string parts;
  for (const auto& [w, n] : where) parts += (parts.empty() ? "" : ", ") + w + " " + std::to_string(n);
  return std::to_string(story.near_misses.size()) + " (" + parts + "), the closest " + num(closest) + " m";
}

std::string place_wait_line(const RunStory& story) {
  if (story.place_waits.empty()) return "none";
  double total = 0;
  const PlaceWait* longest = &story.place_waits.front();
  for (const auto& w : story.place_waits) {
    total += w.end - w.start;
    if (w.end - w.start > longest->end - longest->start) longest = &w;
  }
  return std::to_string(story.place_waits.size()) + ", " + num(total) + " s in all; the longest " +
         num(longest->end - longest->start) + " s, " + longest->robot + " at " + longest->place;
}

std::string signed_percent(double p) { return (p > 0 ? "+" : "") + num(p) + " %"; }

} // namespace

std::string listed(const std::vector<std::string>& names, std::size_t at_most) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > at_most) out += ", ... and " + std::to_string(names.size() - at_most) + " more";
  return out;
}

std::optional<std::string> not_comparable(const runtime::RunSummary& s, const RunStory& story) {
  std::vector<std::string> why;
  if (!story.added.empty() || !story.cancelled.empty()) {
    std::string steered = "it was steered from outside (";
    if (!story.added.empty()) steered += count(story.added.size(), "mission", "missions") + " added";
    if (!story.added.empty() && !story.cancelled.empty()) steered += ", ";
    if (!story.cancelled.empty()) steered += count(story.cancelled.size(), "mission", "missions") + " cancelled";
    why.push_back(steered + ")");
  }
  const std::size_t open = s.missions_unfinished + s.missions_lost;
  if (s.end_reason == "max_time")
    why.push_back("it stopped at its time limit, " + num(s.sim_end_s) + " s, with " + count(open, "mission", "missions") + " open");
  else if (s.end_reason == "interrupted")
    why.push_back("it was interrupted at " + num(s.sim_end_s) + " s, with " + count(open, "mission", "missions") + " open");
  else if (s.end_reason != "all_missions_done")
    why.push_back("it ended early (" + s.end_reason + ") at " + num(s.sim_end_s) + " s");
  if (why.empty()) return std::nullopt;
  std::string out = "not compared: ";
  for (std::size_t i = 0; i < why.size(); ++i) out += (i ? "; " : "") + why[i];
  return out;
}

std::string facts_html(const RunReportInput& in, const RunStory& story) {
  const auto& s = in.result.summary;
  std::string out = "<table class=\"facts\">\n";
  std::string parameters;
  for (const auto& p : in.scenario.parameters) parameters += (parameters.empty() ? "" : ", ") + p.decl.name + " = " + p.value;
  if (!parameters.empty()) out += row("parameters", parameters);
  out += row("seed, allocator, backend", std::to_string(s.seed) + ", " + s.allocator + ", " + s.backend);
  out += row("missions", missions_line(s, story));
  if (!story.added.empty()) out += row("added during the run", listed(story.added));
  if (!story.cancelled.empty()) out += row("cancelled", listed(story.cancelled));
  if (!story.waiting.empty())
    out += row("waited without a bid", count(story.waiting.size(), "mission", "missions") +
                                          " (why: the missions table, \"why it waited\")");
  out += row("makespan", num(s.makespan_s) + " s simulated (the last mission's end); the run stopped at " +
                           num(story.stopped_at) + " s (" + s.end_reason + ")");
  if (const auto* ref = config::matching_reference(in.scenario.references, in.scenario.parameters)) {
    const auto why = not_comparable(s, story);
    out += "<tr class=\"reference\" data-compared=\"" + std::string(why ? "false" : "true") + "\"><th>published result</th><td>" +
           escape(num(ref->makespan_s) + " s (" + ref->source + "); this run: " +
                  (why ? *why : signed_percent((s.makespan_s - ref->makespan_s) / ref->makespan_s * 100.0))) +
           "</td></tr>\n";
  }
  out += "<tr class=\"verdict\" data-ok=\"" + std::string(s.verdict.ok() ? "true" : "false") + "\"><th>invariants</th><td>" +
         escape(verdict_line(s.verdict)) + "</td></tr>\n";
  std::string reasons;
  for (const auto& [reason, n] : s.reallocations_by_reason) reasons += ", " + reason + " " + std::to_string(n);
  out += row("redirections", std::to_string(s.reallocations) + reasons);
  out += row("charging", std::to_string(s.charging_requests) + " requests, " + std::to_string(s.charging_completed) +
                           " completed");
  if (!in.history.empty()) {
    double used = 0;
    for (const auto& [robot, u] : history::energy_used(in.history)) used += u;
    out += row("energy used", num(used) + " % of a battery, all robots together");
    out += "<tr class=\"near-misses\" data-count=\"" + std::to_string(story.near_misses.size()) +
           "\"><th>near misses</th><td>" + escape(near_miss_line(story)) + "</td></tr>\n";
    out += "<tr class=\"place-waits\" data-count=\"" + std::to_string(story.place_waits.size()) +
           "\"><th>waits for a place</th><td>" + escape(place_wait_line(story)) + "</td></tr>\n";
  }
  out += row("collisions", std::to_string(s.collisions_robot_world) + " robot-world, " +
                             std::to_string(s.collisions_robot_robot) + " robot-robot");
  out += row("messages", std::to_string(s.messages) + " between actors");
  out += row("wall time", num(s.wall_s) + " s, " + std::to_string(static_cast<long long>(s.realtime_factor)) +
                            " times real time");
  return out + "</table>\n";
}

std::string stop_note_html(const RunReportInput& in, const RunStory& story) {
  const auto& s = in.result.summary;
  if (s.end_reason == "all_missions_done") return {};
  const std::size_t open = s.missions_unfinished + s.missions_lost;
  std::string why = s.end_reason == "max_time"      ? "stopped at its time limit"
                    : s.end_reason == "interrupted" ? "was interrupted"
                                                    : "ended early (" + s.end_reason + ")";
  return "<p class=\"note stop\">This run " + escape(why) + " at " + num(story.stopped_at) + " s with " +
         escape(count(open, "mission", "missions")) + " open. The charts end at " + num(story.end_time) +
         " s, the last thing a robot or a mission did.</p>\n";
}

std::string violations_html(const history::Verdict& v) {
  if (v.ok()) return {};
  constexpr std::size_t at_most = 100;
  std::string out = "<h3>Invariants broken</h3>\n<table class=\"violations\">\n<tr><th>invariant</th><th>at [s]</th><th>what</th></tr>\n";
  for (std::size_t i = 0; i < v.violations.size() && i < at_most; ++i) {
    const auto& x = v.violations[i];
    out += "<tr class=\"violation\"><td>" + escape(x.invariant) + "</td><td class=\"n\">" + num(x.time) + "</td><td>" +
           escape(x.detail) + "</td></tr>\n";
  }
  out += "</table>\n";
  if (v.violations.size() > at_most)
    out += "<p class=\"how\">... and " + std::to_string(v.violations.size() - at_most) + " more (summary.json lists them all).</p>\n";
  return out;
}

} // namespace hemuro::report
