#pragma once
// Fault injection: faults as real ones would happen, on purpose and
// deterministically under the run's seed, so that supervision and the
// protocols' recovery can be exercised (runtime/faults.hpp reads schedules).
//
//   injector --InjectFault(target, crash | kill | mute)--> scenario supervisor
//       routed down the supervision tree by name to the target, which then
//       crash:  throws, as a bug would (its supervisor sees an abnormal exit and restarts it)
//       kill:   is killed outright (exit reason kill: nothing of its mailbox is processed)
//       mute:   a robot agent that stops answering anyone for `duration` seconds (0: for good)
//   injector --StallRobot, DrainBattery--> world     (protocols/world.hpp): a stuck body, a sudden loss
// Targets are the names of the history: "Thor" (its agent), "Thor/executor" | "/bidder" |
// "/battery" | "/reporter" (its modules), "CStation1" (a station), "CStation1/Spot1" (a spot),
// "CStation1/owner" (a mission owner), "directory", "logger".
// Messages between agents can also be dropped, delayed, duplicated and reordered
// (actors/actor_base.hpp, `tell`), by the run's seeded link faults.

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

enum class FaultKind : std::uint8_t { crash, kill, mute };

std::string_view to_string(FaultKind kind);

struct InjectFault {
  std::string target;   // see above
  FaultKind kind = FaultKind::crash;
  double duration = 0.0; // [s] mute only; 0: for good
  std::string reason;   // what the crash says
};

using FaultTarget = caf::typed_actor<caf::reacts_to<InjectFault>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, InjectFault& x) {
  return f(caf::meta::type_name("InjectFault"), x.target, x.kind, x.duration, x.reason);
}

} // namespace hemuro::proto
