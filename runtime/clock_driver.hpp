#pragma once
// Drives a run's clock until it ends: all its missions ended, the supervision
// tree gave up, nothing is left to happen (stalled), max_time, or an interrupt
// (runtime/interrupt.hpp: interrupted).
//
// Virtual time: CAF's testing scheduler on the calling thread; the clock jumps
// from one timer to the next, as fast as the CPU allows, or at `pace`
// simulated seconds per wall second (a watchable run). Real time: the actors
// run on CAF's threads against the wall clock; the driver only watches.

#include "actors/recorder.hpp"

#include <caf/scheduler/test_coordinator.hpp>

#include <functional>
#include <string>

namespace hemuro::runtime {

struct Progress {
  double sim_time = 0.0;        // [s]
  double max_time = 0.0;        // [s]
  std::size_t missions_done = 0;
  std::size_t missions_total = 0;
};

struct DriveOptions {
  std::size_t declared = 0;                          // missions the scenario declares
  double max_time = 36000.0;                         // [s] simulated
  std::function<void(const Progress&)> on_progress;  // now and then, from the driving thread
  double pace = 0.0;                                 // virtual time: simulated s per wall s; 0: as fast as possible
  // Virtual time: called on the driving thread before every step of the scheduler, where other threads'
  // requests may enter the actor system safely (the testing scheduler is not thread-safe); real time: on
  // every round of the driver's watch.
  std::function<void()> between_steps;
  std::function<bool()> paused;                      // while true, simulated time stands still
  // Asked on every round of the driver's watch (virtual time: every step); a reason ends the run with it
  // (a world node whose robots nodes are all gone: nodes_lost). Empty: go on.
  std::function<std::string()> end_now;
  double start_time = 0.0;                           // [s] real time: where simulated time begins (a resumed run)
};

struct DriveEnd {
  std::string reason;   // all_missions_done | supervision_gave_up | stalled | max_time | interrupted | end_now's reason
  double sim_end = 0.0; // [s] how far the run got
};

DriveEnd drive_virtual(caf::scheduler::test_coordinator& sched, const actors::RunProgress& progress,
                       caf::actor_clock::time_point origin, const DriveOptions& options);

DriveEnd drive_realtime(const actors::RunProgress& progress, double factor, const DriveOptions& options);

} // namespace hemuro::runtime
