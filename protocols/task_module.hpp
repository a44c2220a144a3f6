#pragma once
// The task module's direct commands (thesis 4.1.4.1, enum_TaskMessage):
// addTask assigns a mission without an auction, addEmergency pre-empts.
//
//   owner                                   robot
//     |--- AddTask(offer, auction) ---------->|   request; reply within the award window
//     |<-- TaskAck(accepted | reason) --------|   accepted only when available and feasible
//     |<-- InformDone | Failure --------------|   as in Contract-Net, same auction number
//
//   owner --- AddEmergency(offer, auction) ---> robot
//     the robot stops what it runs (its owner gets Failure(preempted) and re-auctions it),
//     runs the emergency, and reports InformDone | Failure to this owner.

#include "protocols/contract_net.hpp"

namespace hemuro::proto {

struct AddTask {
  MissionOffer offer;
  std::uint32_t auction = 0;
  std::string owner_name;
  MissionInitiator owner;
};

struct TaskAck {
  std::string mission;
  bool accepted = false;
  std::string reason;  // when refused
};

struct AddEmergency {
  MissionOffer offer;
  std::uint32_t auction = 0;
  std::string owner_name;
  MissionInitiator owner;
};

using TaskModule = caf::typed_actor<caf::replies_to<AddTask>::with<TaskAck>, caf::reacts_to<AddEmergency>>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AddTask& x) {
  return f(caf::meta::type_name("AddTask"), x.offer, x.auction, x.owner_name, x.owner);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, TaskAck& x) {
  return f(caf::meta::type_name("TaskAck"), x.mission, x.accepted, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AddEmergency& x) {
  return f(caf::meta::type_name("AddEmergency"), x.offer, x.auction, x.owner_name, x.owner);
}

} // namespace hemuro::proto
