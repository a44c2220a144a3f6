#pragma once
// Mission owner: offers missions and sees each through to completion
// (Contract-Net initiator, protocols/contract_net.hpp; addTask/addEmergency,
// protocols/task_module.hpp). Any agent may own missions; one owner actor
// runs per owning agent, under that agent's name.
//   receives: Proposal, Refusal, Confirm, InformDone, Failure; its timers (announce, round close,
//             award window, watchdog); down messages of executors it monitors
//   sends:    CallForProposals, AcceptProposal, RejectProposal, StartMission, CancelMission, AddTask,
//             AddEmergency; MissionEvent and LogLine to the logger; FindRobots to the directory
//   owns:     every mission it offered, from offer to completed or failed: no mission is dropped.
//             Missions whose bidding windows close together form one round for the allocator.
//   supervised by: the fleet supervisor

#include "actors/actor_base.hpp"
#include "planning/allocation.hpp"

#include <memory>
#include <vector>

namespace hemuro::actors {

struct OwnedMission {
  proto::MissionOffer offer;
  double offer_at = 0.0;       // [s] first offer
  std::string assign;          // "" = auction; else the robot it goes to directly
  bool emergency = false;      // with assign: addEmergency
  double expires_at = 0.0;     // [s] absolute; 0 = never
};

struct AuctionSettings {
  double bid_window = 5.0;       // [s]
  double award_window = 2.0;     // [s]
  double reoffer_interval = 5.0; // [s]
  int max_reallocations = 20;
  double watchdog_grace = 10.0;  // [s] past the relative deadline
};

struct OwnerConfig {
  std::string name;                                  // the owning agent
  std::vector<OwnedMission> missions;
  AuctionSettings auction;
  std::shared_ptr<const planning::Allocator> allocator;
};

proto::MissionInitiator spawn_mission_owner(caf::actor_system& sys, Environment env, OwnerConfig config);

} // namespace hemuro::actors
