#include "runtime/resume.hpp"

#include "actors/mission_owner.hpp"
#include "history/jsonl.hpp"
#include "runtime/run_actors.hpp"

#include <chrono>
#include <fstream>
#include <stdexcept>

namespace hemuro::runtime {

namespace fs = std::filesystem;

namespace {

// Every whole line; an unfinished last line (the process died writing it) is left out.
history::History read_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  history::History out;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      out.push_back(history::from_json_line(line));
    } catch (const history::HistoryError& e) {
      if (in.peek() == std::char_traits<char>::eof()) break;  // torn: the last line
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": " + e.what());
    }
  }
  return out;
}

double seconds_since(fs::file_time_type t) {
  const auto age = fs::file_time_type::clock::now() - t;
  return std::max(0.0, std::chrono::duration<double>(age).count());
}

} // namespace

ResumePoint read_resume_point(const fs::path& out) {
  fs::path file = out / "journal" / "history.jsonl";
  if (!fs::exists(file)) file = out / "history.jsonl";
  if (!fs::exists(file))
    throw std::runtime_error(out.string() + ": holds no run to resume (no journal/history.jsonl)");
  ResumePoint p;
  p.how = "died";
  for (auto& e : read_lines(file)) {
    p.stopped_at = std::max(p.stopped_at, e.time);
    if (e.kind == history::Kind::run_ended) {
      if (e.reason != "interrupted")
        throw std::runtime_error(out.string() + ": its run has ended (" + e.reason + "): there is nothing to resume");
      p.how = "interrupted";
      continue;
    }
    if (e.kind == history::Kind::mission_open) continue;  // the earlier process's report at its stop
    if (e.kind == history::Kind::robot_sample)
      p.robots[e.robot] = {e.position, e.yaw, e.battery};
    p.history.push_back(std::move(e));
  }
  if (p.history.empty()) throw std::runtime_error(file.string() + ": the run recorded nothing yet: run it afresh");
  p.resume_at = p.stopped_at + 0.001;
  p.gap_wall_s = seconds_since(fs::last_write_time(file));
  return p;
}

PreparedRun resumed_run(const PreparedRun& run, const ResumePoint& at) {
  PreparedRun out = run;
  if (run.backend == "ros") return out;
  for (auto& r : out.scenario.robots) {
    auto place = at.robots.find(r.name);
    if (place == at.robots.end()) continue;  // it never moved (or samples were not recorded): where it started
    r.start.value = place->second.position;
    r.yaw = place->second.yaw;
    if (place->second.battery >= 0) r.battery = place->second.battery;
  }
  return out;
}

history::History resume_events(const PreparedRun& run, const ResumePoint& at) {
  std::vector<std::string> actors;
  for (const auto& r : run.scenario.robots) actors.push_back(r.name);
  for (const auto& st : run.scenario.stations) actors.push_back(st.name);
  for (const auto& o : owner_names(run.scenario)) actors.push_back(actors::owner_actor_name(o));
  history::History out;
  for (const auto& name : actors) {
    history::Event down;
    down.time = at.stopped_at;
    down.kind = history::Kind::actor_down;
    down.name = name;
    down.reason = "the run's process " + std::string{at.how == "interrupted" ? "was interrupted" : "died"};
    out.push_back(down);
  }
  history::Event resumed;
  resumed.time = at.resume_at;
  resumed.kind = history::Kind::run_resumed;
  resumed.name = at.how;
  resumed.reason = run.scenario.name;
  resumed.value = at.gap_wall_s;
  out.push_back(resumed);
  for (const auto& name : actors) {
    history::Event up;
    up.time = at.resume_at;
    up.kind = history::Kind::actor_restarted;
    up.name = name;
    up.detail = std::string{resumed_detail};
    out.push_back(up);
  }
  return out;
}

} // namespace hemuro::runtime
