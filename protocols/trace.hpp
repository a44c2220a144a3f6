#pragma once
// Every actor reports what it does to the run's recorder, which keeps the
// run's history (history/event.hpp). The recorder is instrumentation, like a
// test harness's log: it is outside the fault model, lives with the run's
// driver, and is the only way actors reach the host of a run.
//
//   any actor --Trace(event)-------> recorder   one-way; the recorder stamps nothing, the sender did
//   owner     --Trace(event, again)-> recorder   a restarted owner's journaled submission or end, traced
//                                                again (its first trace may have been lost with its node):
//                                                kept only if the recorder holds no such event yet
//   runtime   --GetHistory---------> recorder   reply the history so far, in order

#include "history/event.hpp"
#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::history {

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Event& x) {
  return f(caf::meta::type_name("HistoryEvent"), x.time, x.kind, x.mission, x.auction, x.owner, x.robot, x.station,
           x.name, x.reason, x.detail, x.ok, x.value, x.position, x.yaw, x.battery);
}

} // namespace hemuro::history

namespace hemuro::proto {

struct Trace {
  history::Event event;
  bool again = false;
};

struct GetHistory {};

using Recorder = caf::typed_actor<caf::reacts_to<Trace>, caf::replies_to<GetHistory>::with<history::History>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Trace& x) {
  return f(caf::meta::type_name("Trace"), x.event, x.again);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, GetHistory&) {
  return f(caf::meta::type_name("GetHistory"));
}

} // namespace hemuro::proto
