#include "runtime/run_summary.hpp"

#include "actors/service_front.hpp"
#include "history/missions.hpp"
#include "history/refusals.hpp"
#include "physics/world.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/resume.hpp"
#include "runtime/run.hpp"

#include <algorithm>
#include <set>

namespace hemuro::runtime {

RunSummary summarise(const PreparedRun& run, std::uint64_t seed, double realtime, const history::History& h,
                     const actors::MessageCounters& counters, const physics::World& world,
                     const actors::FrontCounters& directory_front, const actors::FrontCounters& logger_front) {
  RunSummary s;
  s.scenario = run.scenario.name;
  s.seed = seed;
  s.allocator = run.scenario.auction.allocator;
  s.backend = run.backend;
  s.realtime_requested = realtime;
  s.missions_declared = run.scenario.missions.size();
  const history::RunCounts c = history::count(h);
  s.missions_offered = c.offered;
  s.missions_completed = c.completed;
  s.missions_failed = c.failed;
  for (const auto& row : history::mission_rows(h))
    if (row.status == "Failed" && !row.reasons.empty())
      ++s.missions_failed_by_reason[row.reasons.back().substr(row.reasons.back().find(':') + 1)];
  s.missions_cancelled = c.cancelled;
  s.missions_unfinished = c.open;
  s.missions_lost = c.lost + (s.missions_declared > c.booked ? s.missions_declared - c.booked : 0);
  for (const auto& [reason, n] : c.reallocations_by_reason) {
    s.reallocations += n;
    s.reallocations_by_reason[reason] = n;
  }
  s.charging_requests = c.charging_requests;
  s.charging_granted = c.charging_granted;
  s.charging_completed = c.charging_completed;
  s.charging_aborted = c.charging_aborted;
  s.charging_no_offer = c.charging_no_offer;
  s.restarts = c.restarts;
  s.makespan_s = c.makespan;
  for (std::size_t i = 0; i < world.robot_count(); ++i) {
    auto& r = s.robots[world.robot_name(i)];
    r.distance_m = world.robot(i).odometer;
    r.airborne_s = world.robot(i).airborne_time;
    r.status_end = "available";
  }
  for (const auto& e : h) {
    // A robot's last status is its agent's own last word: the directory's may be a status period old.
    if (e.kind == history::Kind::robot_status) s.robots[e.robot].status_end = e.name;
    if (e.kind == history::Kind::actor_down && s.robots.count(e.name)) s.robots[e.name].status_end = "down";
    if (e.kind == history::Kind::actor_restarted && s.robots.count(e.name)) s.robots[e.name].status_end = "available";
    if (e.kind == history::Kind::fault_injected) ++s.faults_injected[e.reason];
    if (e.kind == history::Kind::mission_completed) ++s.robots[e.robot].missions_completed;
    if (e.kind == history::Kind::robot_sample && e.battery >= 0) s.robots[e.robot].battery_end = e.battery;
    if (e.kind == history::Kind::run_resumed) s.gaps.push_back({e.time, e.value, e.name});
    if (e.kind == history::Kind::actor_restarted && e.detail == resumed_detail) --s.restarts;  // the resume's
    if (e.kind == history::Kind::actor_down && e.name == "scenario") s.end_detail = e.reason;
    if (e.kind == history::Kind::mission_open) s.open_missions.push_back({e.mission, e.owner, e.robot, e.reason});
  }
  // Why the missions that ended without a robot, or were still open, waited: their last explanation.
  std::map<std::string, std::vector<planning::RobotRefusal>> explained;
  std::set<std::string> ended_with_a_robot;
  for (const auto& e : h) {
    if (e.kind == history::Kind::mission_unallocated) {
      if (auto r = history::refusals_of_detail(e.detail)) explained[e.mission] = *r;
    } else if (e.kind == history::Kind::mission_completed || e.kind == history::Kind::mission_cancelled ||
               (e.kind == history::Kind::mission_failed && e.reason != planning::unallocated &&
                e.reason != planning::no_capable_robot)) {
      ended_with_a_robot.insert(e.mission);
    }
  }
  for (auto& [mission, reasons] : explained)
    if (!ended_with_a_robot.count(mission)) s.waiting_reasons[mission] = std::move(reasons);
  s.messages = counters.total();
  for (std::size_t k = 0; k < actors::actor_kind_count; ++k) {
    const auto n = counters.received[k].load();
    if (n && static_cast<actors::ActorKind>(k) != actors::ActorKind::recorder)
      s.messages_by_receiver[std::string{actors::to_string(static_cast<actors::ActorKind>(k))}] = n;
  }
  s.link_faults = {{"dropped", counters.dropped.load()},
                   {"delayed", counters.delayed.load()},
                   {"duplicated", counters.duplicated.load()},
                   {"reordered", counters.reordered.load()}};
  s.service_messages_lost = directory_front.dropped + directory_front.refused + logger_front.dropped;
  const auto contacts = world.contacts();
  s.collisions_robot_world = contacts.robot_world;
  s.collisions_robot_robot = contacts.robot_robot;
  return s;
}

int exit_code(const RunSummary& s) {
  if (s.end_reason == "interrupted") return 130;
  const bool broken = std::any_of(s.verdict.violations.begin(), s.verdict.violations.end(),
                                  [](const history::Violation& v) { return v.invariant != "terminated"; });
  if (broken) return 3;
  if (s.missions_lost + s.missions_unfinished > 0) return 2;
  return s.verdict.ok() ? 0 : 3;
}

history::Bounds check_bounds(const config::Scenario& s, double link_delay, double realtime) {
  history::Bounds b;
  b.bid_window = s.auction.bid_window;
  b.award_window = s.auction.award_window;
  b.watchdog_grace = s.auction.watchdog_grace;
  b.charge_bid_window = s.battery.charge_bid_window;
  b.charge_award_window = s.battery.charge_award_window;
  b.slack = 5.0 + s.supervision.restart_delay + 4.0 * link_delay;
  // Against the wall clock, a busy machine delays messages by whatever its scheduler does: half a second
  // of wall time is allowed for it, in simulated seconds.
  if (realtime > 0) b.slack += 0.5 * realtime;
  return b;
}

} // namespace hemuro::runtime
