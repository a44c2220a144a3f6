#include "planning/work_queue.hpp"

#include <algorithm>
#include <cstdio>

namespace hemuro::planning {

ScheduleEnd schedule_end(const Position& here, double battery, double now, const RunningWork& running,
                         const std::deque<QueuedMission>& queue) {
  ScheduleEnd end{here, battery, 0.0};
  if (running.busy) {
    end.position = running.end;
    end.battery -= running.energy_left;
    end.wait = std::max(0.0, running.until - now);
  }
  for (const auto& q : queue) {
    end.position = q.end;
    end.battery -= q.energy;
    end.wait += q.duration;
  }
  return end;
}

BidDecision decide_queued_bid(const Estimate& estimate, const ScheduleEnd& end, double deadline,
                              const BidParams& params, bool holds_work) {
  BidDecision d = decide_bid(estimate, end.battery, deadline, params);
  if (!d.propose || !holds_work) return d;
  if (end.battery - estimate.energy <= params.low_battery) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "queued work leaves %.2f %%, this one would take it to the low threshold",
                  end.battery);
    return {false, buf, 0.0, 0.0, RefusalKind::battery};
  }
  return d;
}

} // namespace hemuro::planning
