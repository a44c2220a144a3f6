#pragma once
// A service's stable address (the directory, the logger): everything sent to
// the front goes on to the service's current incarnation, requests included
// (the answer goes straight back to the requester), so that a restarted
// service needs no one to learn a new handle. While no incarnation is up, a
// request is answered at once with request_receiver_down and a one-way message
// is dropped and counted: every requester bounds its wait anyway, and the
// services' state is soft (re-registrations, statuses).
//   receives: anything (forwarded); (backend_atom, actor) from the service's supervisor
//   owns:     the current incarnation's handle; monitors it

#include <caf/actor.hpp>
#include <caf/actor_system.hpp>
#include <caf/atom.hpp>

#include <atomic>
#include <memory>

namespace hemuro::actors {

using backend_atom = caf::atom_constant<caf::atom("backend")>;

struct FrontCounters {
  std::atomic<std::uint64_t> dropped{0};  // one-way messages that found no incarnation up
  std::atomic<std::uint64_t> refused{0};  // requests answered with request_receiver_down
};

caf::actor spawn_service_front(caf::actor_system& sys, std::shared_ptr<FrontCounters> counters);

} // namespace hemuro::actors
