#pragma once
// Missions from outside the scenario file (a dashboard, a ROS client, a test)
// go to a mission owner through the same book as the scenario's own:
//
//   client --SubmitMission(spec)-------> owner   reply IntakeAnswer: booked, or why not
//   client --WithdrawMission(id, why)--> owner   reply IntakeAnswer: cancelled, or why not
//   client --ListMissions--------------> owner   reply every mission it holds and how it stands
//
// A mission owner's whole face is MissionOwner: Contract-Net initiator plus intake.

#include "protocols/contract_net.hpp"

namespace hemuro::proto {

struct SubmitMission {
  MissionSpec spec;
};

struct WithdrawMission {
  std::string mission;
  std::string reason;
};

struct IntakeAnswer {
  std::string mission;
  bool accepted = false;
  std::string reason;     // when refused
};

struct ListMissions {};

struct MissionEntry {
  MissionSpec spec;
  std::string phase;      // waiting | announced | awarding | executing | completed | failed | cancelled
  std::uint32_t auction = 0;
  std::string executor;
  std::int32_t reallocations = 0;
  std::string end_reason;
};

using MissionIntake =
  caf::typed_actor<caf::replies_to<SubmitMission>::with<IntakeAnswer>,
                   caf::replies_to<WithdrawMission>::with<IntakeAnswer>,
                   caf::replies_to<ListMissions>::with<std::vector<MissionEntry>>>;

using MissionOwner = MissionInitiator::extend_with<MissionIntake>;

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, SubmitMission& x) {
  return f(caf::meta::type_name("SubmitMission"), x.spec);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, WithdrawMission& x) {
  return f(caf::meta::type_name("WithdrawMission"), x.mission, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, IntakeAnswer& x) {
  return f(caf::meta::type_name("IntakeAnswer"), x.mission, x.accepted, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, ListMissions&) {
  return f(caf::meta::type_name("ListMissions"));
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionEntry& x) {
  return f(caf::meta::type_name("MissionEntry"), x.spec, x.phase, x.auction, x.executor, x.reallocations,
           x.end_reason);
}

} // namespace hemuro::proto
