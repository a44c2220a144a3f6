#pragma once
// Fault injection: makes an agent's module (or the agent itself) crash, as a
// real fault would, so that supervision can be exercised on purpose.
//
//   tester --InjectFault(target)--> robot agent --InjectFault--> module (which throws)
//     target "executor" | "bidder" | "battery" | "reporter": that module crashes; the agent
//       restarts it (a running mission is reported to its owner as Failure(failure) and re-auctioned)
//     target "agent": the agent itself crashes; the fleet supervisor restarts it

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

struct InjectFault {
  std::string target;   // executor | bidder | battery | reporter | agent
  std::string reason;   // what the crash says
};

using FaultTarget = caf::typed_actor<caf::reacts_to<InjectFault>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, InjectFault& x) {
  return f(caf::meta::type_name("InjectFault"), x.target, x.reason);
}

} // namespace hemuro::proto
