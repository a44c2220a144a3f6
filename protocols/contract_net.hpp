#pragma once
// Contract-Net (FIPA SC00029H, thesis 4.1.4.1) between a mission owner (the
// initiator) and robots (the participants).
//
//   owner                                       robot
//     |--- CallForProposals(mission, auction) ---->|   bid window (5 s), owner's timer
//     |<-- Proposal(price, energy, duration) ------|   or Refusal(reason)
//     |        window closes: the allocator ranks the bids of the round
//     |--- AcceptProposal ------------------------>|   award window (2 s), owner's timer
//     |<-- Confirm --------------------------------|   re-checked and locked; or Refusal
//     |--- RejectProposal ------------------------>|   every other bidder of the auction
//     |--- StartMission --------------------------->|   owner's watchdog: deadline + grace
//     |<-- InformDone | Failure(reason) ------------|
//     |--- CancelMission --------------------------->|   the owner withdraws
//
// Owner, per mission:
//   waiting --offer time--> announced --window closes--> awarding --Confirm--> executing --InformDone--> completed
//   announced --no bid--> waiting (offered again after the re-offer interval)
//   awarding --Refusal or award window passes--> next candidate; none left --> waiting
//   executing --Failure | watchdog | executor down--> waiting (a reallocation; failed past the limit)
// Robot: available --AcceptProposal, re-check ok--> reserved --StartMission--> executing --> available;
//   reserved --no StartMission within the award window--> available.
// Every message names the mission and its auction number: a message of an
// earlier auction is recognised as stale and ignored (a stale Confirm is cancelled).

#include "protocols/types.hpp"

#include <caf/replies_to.hpp>
#include <caf/typed_actor.hpp>

namespace hemuro::proto {

struct CallForProposals;
struct Proposal;
struct Refusal;
struct AcceptProposal;
struct RejectProposal;
struct Confirm;
struct StartMission;
struct InformDone;
struct Failure;
struct CancelMission;

// The owner's side.
using MissionInitiator =
  caf::typed_actor<caf::reacts_to<Proposal>, caf::reacts_to<Refusal>, caf::reacts_to<Confirm>,
                   caf::reacts_to<InformDone>, caf::reacts_to<Failure>>;

// The robot's side.
using MissionParticipant =
  caf::typed_actor<caf::reacts_to<CallForProposals>, caf::reacts_to<AcceptProposal>, caf::reacts_to<RejectProposal>,
                   caf::reacts_to<StartMission>, caf::reacts_to<CancelMission>>;

struct CallForProposals {
  MissionOffer offer;
  std::uint32_t auction = 0;   // 1 for the first offer, +1 each time the mission is offered again
  std::string owner_name;
  MissionInitiator owner;
  double bid_window = 0.0;     // [s] proposals arriving later are not considered
};

struct Proposal {
  std::string mission;
  std::uint32_t auction = 0;
  std::string bidder_name;
  MissionParticipant bidder;
  double price = 0.0;          // alpha * energy + (1 - alpha) * duration / deadline
  double energy = 0.0;         // [battery %] estimated
  double duration = 0.0;       // [s] estimated
};

// Declines a call for proposals or an award.
struct Refusal {
  std::string mission;
  std::uint32_t auction = 0;
  std::string bidder_name;
  MissionParticipant bidder;
  std::string reason;          // e.g. "busy", "needs 42.00 % of battery, has 35.10 %"
};

struct AcceptProposal {
  MissionOffer offer;          // repeated so that the robot needs no memory of its bid
  std::uint32_t auction = 0;
  std::string owner_name;
  MissionInitiator owner;
};

struct RejectProposal {
  std::string mission;
  std::uint32_t auction = 0;
};

struct Confirm {
  std::string mission;
  std::uint32_t auction = 0;
  std::string executor_name;
  MissionParticipant executor;
  double energy = 0.0;         // [battery %] re-estimated from where the robot is now
  double duration = 0.0;       // [s]
};

struct StartMission {
  std::string mission;
  std::uint32_t auction = 0;
};

struct InformDone {
  std::string mission;
  std::uint32_t auction = 0;
  std::string executor_name;
  double execution_time = 0.0; // [s] from start to done
};

struct Failure {
  std::string mission;
  std::uint32_t auction = 0;
  std::string executor_name;
  FailureReason reason = FailureReason::failure;
  std::string detail;
};

struct CancelMission {
  std::string mission;
  std::uint32_t auction = 0;
  FailureReason reason = FailureReason::cancelled;
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CallForProposals& x) {
  return f(caf::meta::type_name("CallForProposals"), x.offer, x.auction, x.owner_name, x.owner, x.bid_window);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Proposal& x) {
  return f(caf::meta::type_name("Proposal"), x.mission, x.auction, x.bidder_name, x.bidder, x.price, x.energy,
           x.duration);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Refusal& x) {
  return f(caf::meta::type_name("Refusal"), x.mission, x.auction, x.bidder_name, x.bidder, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, AcceptProposal& x) {
  return f(caf::meta::type_name("AcceptProposal"), x.offer, x.auction, x.owner_name, x.owner);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, RejectProposal& x) {
  return f(caf::meta::type_name("RejectProposal"), x.mission, x.auction);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Confirm& x) {
  return f(caf::meta::type_name("Confirm"), x.mission, x.auction, x.executor_name, x.executor, x.energy, x.duration);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StartMission& x) {
  return f(caf::meta::type_name("StartMission"), x.mission, x.auction);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, InformDone& x) {
  return f(caf::meta::type_name("InformDone"), x.mission, x.auction, x.executor_name, x.execution_time);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Failure& x) {
  return f(caf::meta::type_name("Failure"), x.mission, x.auction, x.executor_name, x.reason, x.detail);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CancelMission& x) {
  return f(caf::meta::type_name("CancelMission"), x.mission, x.auction, x.reason);
}

} // namespace hemuro::proto
