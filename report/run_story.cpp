#include "report/run_story.hpp"

#include "history/refusals.hpp"
#include "planning/robot_model.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace hemuro::report {

namespace {

using history::Kind;

bool is_mission_end(Kind k) {
  return k == Kind::mission_completed || k == Kind::mission_failed || k == Kind::mission_cancelled;
}

std::string own_task_kind(const std::string& task) {
  if (task == planning::charging_task) return "charging";
  if (task == planning::emergency_task) return "emergency";
  return "own";
}

void read_history(const history::History& history, RunStory& story) {
  std::unordered_map<std::string, RobotStory*> robots;
  for (auto& r : story.robots) robots[r.name] = &r;
  std::map<std::string, Execution> open;  // by robot
  auto close_step = [](Execution& e, double t) {
    if (!e.steps.empty()) e.steps.back().end = t;
  };
  std::map<std::string, Charging> docked;
  for (const auto& e : history) {
    story.stopped_at = std::max(story.stopped_at, e.time);
    if (e.kind == Kind::robot_final) continue;  // where the robots stand at the stop: nothing they did
    // The charts end with the last thing a robot or a mission did, not with offers nobody took.
    if ((!e.robot.empty() && e.kind != Kind::mission_offered) || is_mission_end(e.kind))
      story.end_time = std::max(story.end_time, e.time);
    const auto found = e.robot.empty() ? robots.end() : robots.find(e.robot);
    RobotStory* robot = found == robots.end() ? nullptr : found->second;
    if (robot && e.battery >= 0) robot->battery.push_back({e.time, e.battery});
    switch (e.kind) {
    case Kind::robot_sample:
      if (robot && (robot->path.empty() || !(robot->path.back() == e.position))) robot->path.push_back(e.position);
      break;
    case Kind::execution_began: {
      // A job without an owner is the robot's own: its trip to charge, or an emergency landing.
      Execution x{e.robot, e.mission, e.time, e.time, false, "", {}};
      if (e.owner.empty()) x.kind = own_task_kind(e.name);
      open[e.robot] = std::move(x);
      break;
    }
    case Kind::execution_step:
      if (auto it = open.find(e.robot); it != open.end()) {
        close_step(it->second, e.time);
        it->second.steps.push_back({e.name, e.reason, e.time, e.time});
      }
      break;
    case Kind::execution_ended:
      if (auto it = open.find(e.robot); it != open.end()) {
        close_step(it->second, e.time);
        it->second.end = e.time;
        it->second.ok = e.ok;
        it->second.completed = e.ok && it->second.kind == "mission";
        it->second.outcome = e.ok ? "" : e.reason;
        story.executions.push_back(std::move(it->second));
        open.erase(it);
      }
      break;
    case Kind::mission_reallocated:
      story.redirections.push_back({e.robot, e.mission, e.reason, e.time});
      break;
    case Kind::mission_unallocated: {
      Waiting w{e.time, static_cast<std::uint32_t>(e.value), {}, {}};
      if (auto refusals = history::refusals_of_detail(e.detail)) w.refusals = std::move(*refusals);
      else w.text = e.detail;
      story.waiting[e.mission] = std::move(w);
      break;
    }
    case Kind::near_miss:
      story.near_misses.push_back({e.robot, e.name, e.reason, e.value, e.time});
      break;
    case Kind::place_waited:
      story.place_waits.push_back({e.robot, e.name, e.detail, e.time - std::max(0.0, e.value), e.time});
      break;
    case Kind::charge_requested:
      ++story.charging_requests[e.robot];
      break;
    case Kind::spot_occupied:
      docked[e.robot] = Charging{e.robot, e.station, e.time, e.time};
      break;
    case Kind::charge_ended:
    case Kind::spot_released:
      if (auto it = docked.find(e.robot); it != docked.end()) {
        it->second.end = e.time;
        story.charging.push_back(it->second);
        docked.erase(it);
      }
      break;
    default:
      break;
    }
  }
  // Still running when the run stopped: drawn to the stop.
  for (auto& [robot, e] : open) {
    close_step(e, story.stopped_at);
    e.end = story.stopped_at;
    e.outcome = "running";
    story.end_time = std::max(story.end_time, story.stopped_at);
    story.executions.push_back(std::move(e));
  }
  for (auto& [robot, c] : docked) {
    c.end = story.stopped_at;
    story.end_time = std::max(story.end_time, story.stopped_at);
    story.charging.push_back(c);
  }
}

void read_mission_rows(const runtime::RunResult& result, RunStory& story) {
  for (const auto& m : result.missions) {
    if (m.finished >= 0) story.end_time = std::max(story.end_time, m.finished);
    if (m.executor.empty() || m.started < 0) continue;
    const double end = m.finished >= 0 ? m.finished : result.summary.sim_end_s;
    const bool done = m.status == "Complete";
    story.executions.push_back({m.executor, m.id, m.started, end, done, m.status, {}, "mission", done});
    story.end_time = std::max(story.end_time, end);
  }
  story.stopped_at = result.summary.sim_end_s;
}

} // namespace

std::string describe(const Waiting& w) {
  if (w.refusals.empty()) return w.text;
  std::string out;
  for (const auto& r : w.refusals) {
    out += (out.empty() ? "" : "; ") + r.robot + ": " + std::string(planning::to_string(r.kind));
    if (!r.reason.empty()) out += " (" + r.reason + ")";
  }
  return out;
}

RunStory story_of(const config::Scenario& scenario, const runtime::RunResult& result, const history::History& history) {
  RunStory story;
  for (const auto& r : scenario.robots) {
    RobotStory robot{r.name, r.model, {{0.0, r.battery}}, {r.start.value}};
    story.robots.push_back(std::move(robot));
  }
  story.from_history = !history.empty();
  if (story.from_history) read_history(history, story);
  else read_mission_rows(result, story);
  story.stopped_at = std::max(story.stopped_at, result.summary.sim_end_s);
  std::sort(story.executions.begin(), story.executions.end(),
            [](const Execution& a, const Execution& b) { return a.start < b.start; });
  std::set<std::string> declared;
  for (const auto& m : scenario.missions) declared.insert(m.id);
  for (const auto& m : result.missions) {
    if (!declared.count(m.id)) story.added.push_back(m.id);
    if (m.status == "Cancelled") story.cancelled.push_back(m.id);
  }
  return story;
}

} // namespace hemuro::report
