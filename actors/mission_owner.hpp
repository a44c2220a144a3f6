#pragma once
// Mission owner: offers missions and sees each through to an end (Contract-Net
// initiator, protocols/contract_net.hpp; addTask/addEmergency,
// protocols/task_module.hpp; missions submitted while the run goes on,
// protocols/intake.hpp). Any agent may own missions; one owner actor runs per
// owning agent, named "<agent>/owner". The decisions are its book's
// (planning::MissionBook); the actor carries messages and timers only.
//   receives: Proposal, Refusal, Confirm, InformDone, Failure, MissionState; SubmitMission,
//             WithdrawMission, ListMissions; its book's timers and its refresh timer; down messages of
//             the executors it watches
//   sends:    CallForProposals, AcceptProposal, RejectProposal, StartMission, CancelMission, OutcomeAck,
//             QueryMission, AddTask, AddEmergency; FindRobots, RegisterOwner to the directory; LogLine to
//             the logger; the book's facts as history to the recorder
//   owns:     its book, journaled fact by fact (synced before a start and at every end): a restarted
//             owner replays the journal and picks up every open mission where it stood
//   supervised by: the owner supervisor

#include "actors/actor_base.hpp"
#include "planning/mission_book.hpp"
#include "protocols/intake.hpp"

#include <atomic>
#include <memory>
#include <vector>

namespace hemuro::actors {

struct OwnerConfig {
  std::string name;                                  // the owning agent
  std::vector<planning::MissionSpec> missions;       // the scenario's
  planning::BookSettings auction;
  std::shared_ptr<const planning::Allocator> allocator;
  double refresh_period = 5.0;                       // [s] between registrations with the directory
  // Non-null: it runs on another node, and this one stands by while the flag is set (actors/supervisor.hpp).
  std::shared_ptr<const std::atomic<bool>> standby;
};

inline std::string owner_actor_name(const std::string& agent) { return agent + "/owner"; }

proto::MissionOwner spawn_mission_owner(caf::actor_system& sys, Environment env, OwnerConfig config);

} // namespace hemuro::actors
