#include "report/run_story.hpp"

#include <algorithm>

namespace hemuro::report {

namespace {

using history::Kind;

RobotStory* robot_named(RunStory& story, const std::string& name) {
  for (auto& r : story.robots)
    if (r.name == name) return &r;
  return nullptr;
}

void read_history(const history::History& history, RunStory& story) {
  std::map<std::string, Execution> open;  // by robot
  auto close_step = [](Execution& e, double t) {
    if (!e.steps.empty()) e.steps.back().end = t;
  };
  std::map<std::string, Charging> docked;
  for (const auto& e : history) {
    story.end_time = std::max(story.end_time, e.time);
    RobotStory* robot = e.robot.empty() ? nullptr : robot_named(story, e.robot);
    if (robot && e.battery >= 0) robot->battery.push_back({e.time, e.battery});
    switch (e.kind) {
    case Kind::robot_sample:
      if (robot && (robot->path.empty() || !(robot->path.back() == e.position))) robot->path.push_back(e.position);
      break;
    case Kind::execution_began:
      // A job without an owner is the robot's own charging sequence, not a mission.
      open[e.robot] = Execution{e.robot, e.mission, e.time, e.time, false, e.owner.empty() ? "charging" : "", {}};
      break;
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
        const bool own = it->second.outcome == "charging";
        it->second.completed = e.ok && !own;
        if (!own) it->second.outcome = e.ok ? "" : e.reason;
        story.executions.push_back(std::move(it->second));
        open.erase(it);
      }
      break;
    case Kind::mission_reallocated:
      story.redirections.push_back({e.robot, e.mission, e.reason, e.time});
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
  // Still running when the run stopped.
  for (auto& [robot, e] : open) {
    close_step(e, story.end_time);
    e.end = story.end_time;
    e.outcome = "running";
    story.executions.push_back(std::move(e));
  }
  for (auto& [robot, c] : docked) {
    c.end = story.end_time;
    story.charging.push_back(c);
  }
}

void read_mission_rows(const runtime::RunResult& result, RunStory& story) {
  for (const auto& m : result.missions) {
    if (m.executor.empty() || m.started < 0) continue;
    const double end = m.finished >= 0 ? m.finished : result.summary.sim_end_s;
    story.executions.push_back({m.executor, m.id, m.started, end, m.status == "Complete", m.status, {}});
    story.end_time = std::max(story.end_time, end);
  }
}

} // namespace

RunStory story_of(const config::Scenario& scenario, const runtime::RunResult& result, const history::History& history) {
  RunStory story;
  for (const auto& r : scenario.robots) {
    RobotStory robot{r.name, r.model, {{0.0, r.battery}}, {r.start.value}};
    story.robots.push_back(std::move(robot));
  }
  story.from_history = !history.empty();
  if (story.from_history) read_history(history, story);
  else read_mission_rows(result, story);
  story.end_time = std::max({story.end_time, result.summary.makespan_s, result.summary.sim_end_s});
  std::sort(story.executions.begin(), story.executions.end(),
            [](const Execution& a, const Execution& b) { return a.start < b.start; });
  return story;
}

} // namespace hemuro::report
