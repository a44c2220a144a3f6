#include "runtime/clock_driver.hpp"

#include "runtime/interrupt.hpp"

#include <chrono>
#include <thread>

namespace hemuro::runtime {

namespace {

using wall_clock = std::chrono::steady_clock;

double clock_seconds(caf::actor_clock::duration_type d) { return std::chrono::duration<double>(d).count(); }

bool all_done(const actors::RunProgress& p, std::size_t declared) {
  const auto booked = p.booked.load(std::memory_order_acquire);
  return booked >= declared && booked > 0 && p.ended.load(std::memory_order_acquire) >= booked;
}

Progress progress_of(const actors::RunProgress& p, double max_time, double sim_time) {
  return {sim_time, max_time, p.ended.load(), p.booked.load()};
}

} // namespace

DriveEnd drive_virtual(caf::scheduler::test_coordinator& sched, const actors::RunProgress& progress,
                       const caf::actor_clock::time_point origin, const DriveOptions& o) {
  auto last_report = wall_clock::now();
  // With a pace, simulated time follows the wall clock from this anchor (moved while paused).
  auto anchor_wall = wall_clock::now();
  double anchor_sim = 0.0;
  DriveEnd end;
  for (;;) {
    if (o.between_steps) o.between_steps();
    sched.run();
    end.sim_end = clock_seconds(sched.clock().now() - origin);
    if (all_done(progress, o.declared)) return end.reason = "all_missions_done", end;
    if (progress.gave_up.load()) return end.reason = "supervision_gave_up", end;
    if (interrupt_requested()) return end.reason = "interrupted", end;
    if (o.end_now)
      if (auto reason = o.end_now(); !reason.empty()) return end.reason = reason, end;
    if (o.on_progress && wall_clock::now() - last_report > std::chrono::milliseconds(100)) {
      last_report = wall_clock::now();
      o.on_progress(progress_of(progress, o.max_time, end.sim_end));
    }
    if (o.paused && o.paused()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      anchor_wall = wall_clock::now();
      anchor_sim = end.sim_end;
      continue;
    }
    if (!sched.has_pending_timeout()) {
      if (o.between_steps) {  // someone outside may still send work: wait for it a little
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (o.pace > 0) continue;
      }
      return end.reason = "stalled", end;
    }
    const double next = clock_seconds(sched.clock().schedule().begin()->first - origin);
    if (next > o.max_time) return end.reason = "max_time", end;  // sim_end: how far the run really got
    if (o.pace > 0) {
      const double due = anchor_sim + std::chrono::duration<double>(wall_clock::now() - anchor_wall).count() * o.pace;
      if (next > due) {
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(0.02, (next - due) / o.pace)));
        continue;
      }
    }
    sched.trigger_timeout();
  }
}

DriveEnd drive_realtime(const actors::RunProgress& progress, double factor, const DriveOptions& o) {
  const auto start = wall_clock::now();
  const auto wall_limit = std::chrono::duration<double>((o.max_time - o.start_time) / factor);
  DriveEnd end;
  for (;;) {
    if (o.between_steps) o.between_steps();
    end.sim_end = o.start_time + std::chrono::duration<double>(wall_clock::now() - start).count() * factor;
    if (all_done(progress, o.declared)) return end.reason = "all_missions_done", end;
    if (progress.gave_up.load()) return end.reason = "supervision_gave_up", end;
    if (interrupt_requested()) return end.reason = "interrupted", end;
    if (o.end_now)
      if (auto reason = o.end_now(); !reason.empty()) return end.reason = reason, end;
    if (wall_clock::now() - start >= wall_limit) return end.reason = "max_time", end;
    if (o.on_progress) o.on_progress(progress_of(progress, o.max_time, end.sim_end));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

} // namespace hemuro::runtime
