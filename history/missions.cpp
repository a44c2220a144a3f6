#include "history/missions.hpp"

#include <algorithm>

namespace hemuro::history {

std::vector<MissionRow> mission_rows(const History& history) {
  std::map<std::string, MissionRow> rows;
  for (const Event& e : history) {
    if (e.mission.empty() || (e.kind != Kind::mission_submitted && !rows.count(e.mission))) continue;
    MissionRow& r = rows[e.mission];
    switch (e.kind) {
      case Kind::mission_submitted:
        r.id = e.mission;
        r.task = e.name;
        r.owner = e.owner;
        r.deadline = e.value;
        break;
      case Kind::mission_offered:
        if (r.offered < 0) r.offered = e.time;
        r.auctions = std::max(r.auctions, e.auction);
        if (r.status == "Pending") r.status = "Allocating";
        break;
      case Kind::mission_started:
        r.allocated = r.started = e.time;
        r.executor = e.robot;
        r.estimated = e.value;
        r.status = "Executing";
        break;
      case Kind::mission_reallocated:
        ++r.reallocations;
        r.reasons.push_back(e.reason);
        r.status = "Allocating";
        break;
      case Kind::mission_completed:
        r.finished = e.time;
        r.executor = e.robot;
        r.actual = e.value;
        r.status = "Complete";
        break;
      case Kind::mission_failed:
        r.finished = e.time;
        r.status = "Failed";
        r.reasons.push_back("gave_up:" + e.reason);
        break;
      case Kind::mission_cancelled:
        r.finished = e.time;
        r.status = "Cancelled";
        break;
      case Kind::mission_open: r.open_reason = e.reason; break;
      default: break;
    }
  }
  std::vector<MissionRow> out;
  for (auto& [id, row] : rows) out.push_back(std::move(row));
  return out;
}

RunCounts count(const History& history) {
  RunCounts c;
  for (const Event& e : history) {
    switch (e.kind) {
      case Kind::mission_reallocated: ++c.reallocations_by_reason[e.reason]; break;
      case Kind::charge_requested: ++c.charging_requests; break;
      case Kind::spot_reserved: ++c.charging_granted; break;
      case Kind::charge_ended:
        if (e.ok) ++c.charging_completed;
        else if (e.reason == "no_offer") ++c.charging_no_offer;
        else ++c.charging_aborted;
        break;
      case Kind::actor_restarted: ++c.restarts; break;
      case Kind::mission_completed:
      case Kind::mission_failed:
      case Kind::mission_cancelled: c.makespan = std::max(c.makespan, e.time); break;
      default: break;
    }
  }
  for (const auto& r : mission_rows(history)) {
    ++c.booked;
    if (r.offered >= 0) ++c.offered;
    if (r.status == "Complete") ++c.completed;
    else if (r.status == "Failed") ++c.failed;
    else if (r.status == "Cancelled") ++c.cancelled;
    else if (!r.open_reason.empty()) ++c.open;
    else ++c.lost;
  }
  return c;
}

} // namespace hemuro::history
