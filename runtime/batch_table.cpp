#include "runtime/batch_table.hpp"

#include "config/reference_results.hpp"
#include "runtime/outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

} // namespace

BatchTable batch_table(const BatchResult& batch) {
  std::vector<std::string> parameters;
  std::set<std::string> reasons;
  for (const auto& r : batch.runs) {
    for (const auto& p : r.prepared->scenario.parameters)
      if (std::find(parameters.begin(), parameters.end(), p.decl.name) == parameters.end())
        parameters.push_back(p.decl.name);
    for (const auto& [reason, n] : r.result.summary.reallocations_by_reason) reasons.insert(reason);
  }

  BatchTable t;
  t.columns = {"run", "folder", "scenario"};
  t.columns.insert(t.columns.end(), parameters.begin(), parameters.end());
  for (const char* c : {"seed", "end_reason", "makespan_s", "reference_makespan_s", "reference", "missions", "completed",
                        "failed", "lost", "unfinished", "reallocations"})
    t.columns.emplace_back(c);
  for (const auto& reason : reasons) t.columns.push_back("realloc_" + reason);
  for (const char* c : {"charging_requests", "charging_completed", "collisions_robot_world", "collisions_robot_robot",
                        "energy_used_pct", "distance_m", "wall_s", "realtime_factor", "messages"})
    t.columns.emplace_back(c);

  for (const auto& r : batch.runs) {
    const auto& s = r.result.summary;
    const auto& scenario = r.prepared->scenario;
    std::vector<std::string> row{std::to_string(r.index + 1), r.folder.generic_string(), scenario.name};
    for (const auto& name : parameters) {
      std::string value;
      for (const auto& p : scenario.parameters)
        if (p.decl.name == name) value = p.value;
      row.push_back(value);
    }
    const auto* reference = config::matching_reference(scenario.references, scenario.parameters);
    double distance = 0.0;
    for (const auto& [robot, figures] : s.robots) distance += figures.distance_m;
    row.push_back(std::to_string(r.seed));
    row.push_back(s.end_reason);
    row.push_back(fixed(s.makespan_s, 3));
    row.push_back(reference ? fixed(reference->makespan_s, 3) : "");
    row.push_back(reference ? reference->source : "");
    for (const auto n : {s.missions_declared, s.missions_completed, s.missions_failed, s.missions_lost,
                         s.missions_unfinished})
      row.push_back(std::to_string(n));
    row.push_back(std::to_string(s.reallocations));
    for (const auto& reason : reasons) {
      auto it = s.reallocations_by_reason.find(reason);
      row.push_back(std::to_string(it == s.reallocations_by_reason.end() ? 0 : it->second));
    }
    for (const auto n : {s.charging_requests, s.charging_completed, s.collisions_robot_world, s.collisions_robot_robot})
      row.push_back(std::to_string(n));
    row.push_back(r.energy_used_pct ? fixed(*r.energy_used_pct, 2) : "");
    row.push_back(fixed(distance, 2));
    row.push_back(fixed(s.wall_s, 4));
    row.push_back(fixed(s.realtime_factor, 1));
    row.push_back(std::to_string(s.messages));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<BatchConfiguration> batch_configurations(const BatchResult& batch) {
  std::vector<BatchConfiguration> out;
  for (const auto& r : batch.runs) {
    const std::string& name = r.prepared->scenario.name;
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const BatchConfiguration& c) { return c.scenario == name && c.settings == r.run.settings; });
    if (it == out.end()) {
      BatchConfiguration c;
      c.scenario = name;
      c.settings = r.run.settings;
      const auto& scenario = r.prepared->scenario;
      if (const auto* ref = config::matching_reference(scenario.references, scenario.parameters)) {
        c.reference_makespan_s = ref->makespan_s;
        c.reference = ref->source;
      }
      out.push_back(std::move(c));
      it = std::prev(out.end());
    }
    it->runs.push_back(r.index);
    const auto& s = r.result.summary;
    it->missions += s.missions_declared;
    it->completed += s.missions_completed;
    it->failed += s.missions_failed;
    it->lost += s.missions_lost;
    it->unfinished += s.missions_unfinished;
  }
  for (auto& c : out) {
    std::vector<double> makespans;
    for (auto i : c.runs) makespans.push_back(batch.runs[i].result.summary.makespan_s);
    std::sort(makespans.begin(), makespans.end());
    c.makespan_min = makespans.front();
    c.makespan_max = makespans.back();
    const std::size_t n = makespans.size();
    c.makespan_median = n % 2 ? makespans[n / 2] : (makespans[n / 2 - 1] + makespans[n / 2]) / 2.0;
  }
  return out;
}

void write_csv(const std::filesystem::path& file, const BatchTable& table) {
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csv_field(fields[i]);
    out << '\n';
  };
  line(table.columns);
  for (const auto& row : table.rows) line(row);
  write_output(file, out.str());
}

} // namespace hemuro::runtime
