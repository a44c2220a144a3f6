#include "planning/work_log.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace hemuro::planning {

namespace {

constexpr std::string_view kinds[] = {"running", "ended", "acknowledged"};

std::string escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> fields(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\t') fields.emplace_back();
    else if (line[i] == '\\' && i + 1 < line.size()) {
      const char n = line[++i];
      fields.back() += n == 't' ? '\t' : n == 'n' ? '\n' : n;
    } else fields.back() += line[i];
  }
  return fields;
}

} // namespace

std::string encode(const WorkRecord& r) {
  char time[40];
  std::snprintf(time, sizeof time, "%.17g", r.execution_time);
  std::string out{kinds[static_cast<int>(r.kind)]};
  for (const std::string& f : {escape(r.mission), std::to_string(r.auction), escape(r.owner), std::string{r.ok ? "1" : "0"},
                               std::string{to_string(r.reason)}, escape(r.detail), std::string{time}})
    out += "\t" + f;
  return out;
}

std::variant<WorkRecord, std::string> decode_work(std::string_view line) {
  const auto f = split(line);
  if (f.size() != 8) return "a work record has 8 fields, this one " + std::to_string(f.size());
  WorkRecord r;
  const auto kind = std::find(std::begin(kinds), std::end(kinds), f[0]);
  if (kind == std::end(kinds)) return "unknown work record '" + f[0] + "'";
  r.kind = static_cast<WorkRecord::Kind>(kind - std::begin(kinds));
  r.mission = f[1];
  if (auto [p, ec] = std::from_chars(f[2].data(), f[2].data() + f[2].size(), r.auction);
      ec != std::errc{} || p != f[2].data() + f[2].size())
    return "bad auction '" + f[2] + "'";
  r.owner = f[3];
  if (f[4] != "0" && f[4] != "1") return "bad ok flag '" + f[4] + "'";
  r.ok = f[4] == "1";
  const auto reason = parse_failure_reason(f[5]);
  if (!reason) return "unknown failure reason '" + f[5] + "'";
  r.reason = *reason;
  r.detail = f[6];
  if (auto [p, ec] = std::from_chars(f[7].data(), f[7].data() + f[7].size(), r.execution_time);
      ec != std::errc{} || p != f[7].data() + f[7].size())
    return "bad execution time '" + f[7] + "'";
  return r;
}

WorkState replay(const std::vector<WorkRecord>& records) {
  WorkState s;
  auto same = [](const WorkRecord& a, const WorkRecord& b) { return a.mission == b.mission && a.auction == b.auction; };
  for (const auto& r : records) {
    switch (r.kind) {
      case WorkRecord::Kind::running: s.interrupted.push_back(r); break;
      case WorkRecord::Kind::ended:
        std::erase_if(s.interrupted, [&](const WorkRecord& x) { return same(x, r); });
        std::erase_if(s.unacknowledged, [&](const WorkRecord& x) { return same(x, r); });
        s.unacknowledged.push_back(r);
        break;
      case WorkRecord::Kind::acknowledged:  // it ended, whether or not its ended record could be read
        std::erase_if(s.interrupted, [&](const WorkRecord& x) { return same(x, r); });
        std::erase_if(s.unacknowledged, [&](const WorkRecord& x) { return same(x, r); });
        std::erase_if(s.acknowledged, [&](const WorkRecord& x) { return same(x, r); });
        s.acknowledged.push_back(r);
        break;
    }
  }
  return s;
}

std::vector<std::string> open_before(const std::vector<WorkRecord>& records, std::size_t position) {
  const WorkState s = replay(records);
  std::vector<std::string> out;
  auto consider = [&](const WorkRecord& open) {
    for (std::size_t i = position; i < records.size(); ++i)
      if (records[i].mission == open.mission && records[i].auction == open.auction) return;
    if (std::find(out.begin(), out.end(), open.mission) == out.end()) out.push_back(open.mission);
  };
  for (const auto& r : s.interrupted) consider(r);
  for (const auto& r : s.unacknowledged) consider(r);
  return out;
}

} // namespace hemuro::planning
