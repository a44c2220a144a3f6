#include "runtime/batch_table.hpp"

#include "runtime/outputs.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace hemuro::runtime {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double median_of_sorted(const std::vector<double>& xs) {
  const std::size_t n = xs.size();
  return n % 2 ? xs[n / 2] : (xs[n / 2 - 1] + xs[n / 2]) / 2.0;
}

} // namespace

RecordSource records_of(const std::vector<RunRecord>& records) {
  return [&records](const RecordVisitor& visit) {
    for (const auto& r : records) visit(r);
  };
}

std::vector<std::string> TableColumns::names() const {
  std::vector<std::string> c{"run", "folder", "scenario"};
  c.insert(c.end(), parameters.begin(), parameters.end());
  for (const char* name : {"seed", "end_reason", "makespan_s", "reference_makespan_s", "reference", "missions",
                           "completed", "failed", "lost", "unfinished", "reallocations"})
    c.emplace_back(name);
  for (const auto& reason : reasons) c.push_back("realloc_" + reason);
  for (const char* name : {"charging_requests", "charging_completed", "collisions_robot_world", "collisions_robot_robot",
                           "energy_used_pct", "distance_m", "wall_s", "realtime_factor", "messages"})
    c.emplace_back(name);
  return c;
}

TableColumns table_columns(const RecordSource& records) {
  TableColumns t;
  records([&](const RunRecord& r) {
    for (const auto& [name, value] : r.parameters)
      if (std::find(t.parameters.begin(), t.parameters.end(), name) == t.parameters.end()) t.parameters.push_back(name);
    for (const auto& [reason, n] : r.reallocations_by_reason) t.reasons.insert(reason);
  });
  return t;
}

std::vector<std::string> table_row(const RunRecord& r, const TableColumns& columns) {
  std::vector<std::string> row{std::to_string(r.index + 1), r.folder, r.scenario};
  for (const auto& name : columns.parameters) {
    std::string value;
    for (const auto& [n, v] : r.parameters)
      if (n == name) value = v;
    row.push_back(value);
  }
  row.push_back(std::to_string(r.seed));
  row.push_back(r.end_reason);
  row.push_back(fixed(r.makespan_s, 3));
  row.push_back(r.reference_makespan_s ? fixed(*r.reference_makespan_s, 3) : "");
  row.push_back(r.reference);
  for (const auto n : {r.missions, r.completed, r.failed, r.lost, r.unfinished}) row.push_back(std::to_string(n));
  row.push_back(std::to_string(r.reallocations));
  for (const auto& reason : columns.reasons) {
    const auto it = r.reallocations_by_reason.find(reason);
    row.push_back(std::to_string(it == r.reallocations_by_reason.end() ? 0 : it->second));
  }
  for (const auto n : {r.charging_requests, r.charging_completed, r.collisions_robot_world, r.collisions_robot_robot})
    row.push_back(std::to_string(n));
  row.push_back(r.energy_used_pct ? fixed(*r.energy_used_pct, 2) : "");
  row.push_back(fixed(r.distance_m, 2));
  row.push_back(fixed(r.wall_s, 4));
  row.push_back(fixed(r.realtime_factor, 1));
  row.push_back(std::to_string(r.messages));
  return row;
}

BatchTable batch_table(const RecordSource& records) {
  const auto columns = table_columns(records);
  BatchTable t;
  t.columns = columns.names();
  records([&](const RunRecord& r) { t.rows.push_back(table_row(r, columns)); });
  return t;
}

void write_table_csv(const std::filesystem::path& file, const RecordSource& records) {
  const auto columns = table_columns(records);
  storage::OutputStream out(file, false);  // table.csv.partial until every row is in (runtime/outputs.hpp)
  auto line = [&](const std::vector<std::string>& fields) {
    std::string text;
    for (std::size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + csv_field(fields[i]);
    out.write(text + '\n');
  };
  line(columns.names());
  records([&](const RunRecord& r) { line(table_row(r, columns)); });
  out.commit();
}

std::vector<BatchConfiguration> batch_configurations(const RecordSource& records) {
  std::vector<BatchConfiguration> out;
  std::vector<std::vector<double>> makespans;
  std::map<std::pair<std::string, config::ParameterSettings>, std::size_t> index;
  records([&](const RunRecord& r) {
    auto [it, added] = index.try_emplace({r.scenario, r.settings}, out.size());
    if (added) {
      BatchConfiguration c;
      c.scenario = r.scenario;
      c.settings = r.settings;
      c.missions_per_run = r.missions;
      c.reference_makespan_s = r.reference_makespan_s;
      c.reference = r.reference;
      out.push_back(std::move(c));
      makespans.emplace_back();
    }
    auto& c = out[it->second];
    c.runs.push_back(r.index);
    c.missions += r.missions;
    c.completed += r.completed;
    c.failed += r.failed;
    c.lost += r.lost;
    c.unfinished += r.unfinished;
    makespans[it->second].push_back(r.makespan_s);
  });
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto& m = makespans[i];
    std::sort(m.begin(), m.end());
    out[i].makespan_min = m.front();
    out[i].makespan_max = m.back();
    out[i].makespan_median = median_of_sorted(m);
  }
  return out;
}

} // namespace hemuro::runtime
