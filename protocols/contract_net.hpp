#pragma once
// Contract-Net (FIPA SC00029H, thesis 4.1.4.1) between a mission owner (the
// initiator) and robots (the participants).
//
//   owner                                       robot
//     |--- CallForProposals(mission, auction) ---->|   bid window (5 s), owner's timer
//     |<-- Proposal(price, energy, duration) ------|   or Refusal(reason, incapable: never this kind)
//     |        window closes: the allocator ranks the bids of the round
//     |--- AcceptProposal ------------------------>|   award window (2 s), owner's timer
//     |<-- Confirm --------------------------------|   re-checked and locked; or Refusal
//     |--- RejectProposal ------------------------>|   every other bidder of the auction
//     |--- StartMission --------------------------->|   journaled (synced) first; owner's watchdog:
//     |                                              |   deadline + grace
//     |<-- InformDone | Failure(reason) ------------|   repeated by the robot until acknowledged
//     |--- OutcomeAck ------------------------------>|   once the outcome is journaled
//     |--- CancelMission --------------------------->|   the owner withdraws
//     |--- QueryMission ---------------------------->|   a restarted owner asks how a started mission stands
//     |<-- MissionState -----------------------------|
//
// The owner's side is planning::MissionBook (planning/mission_book.hpp, with
// its state diagram); the robot's, planning::RobotBook (planning/robot_book.hpp), which the robot
// agent carries out:
//   available --AcceptProposal, re-check ok--> reserved --StartMission--> executing --> available
//   reserved --no StartMission within twice the award window--> available, Failure(no_start)
//   a repeated AcceptProposal or StartMission for a mission held, running or owed changes nothing
// A robot may hold a queue of missions (the scenario's `queue`, 1 = the thesis's rule): it then bids
// while it works, Confirm says how long until it can begin (`wait`), and StartMission says by when it
// must begin (`begin_by`); one it cannot begin by then it reports as Failure(timeout) without running
// it, so the owner's watchdog (begin_by + deadline + grace) never gives away a mission that runs.
//   executing stops at the mission's relative deadline on its own clock: the owner's watchdog,
//   deadline + grace after the start, never gives the mission to another robot while it runs.
// Every message names the mission and its auction number: a message of an
// earlier auction is recognised as stale and ignored (a stale Confirm is
// cancelled), repeated messages change nothing, and outcomes are kept by the
// robot until the owner acknowledges them, so a restarted owner still gets them.

#include "planning/refusal.hpp"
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
struct OutcomeAck;
struct CancelMission;
struct QueryMission;
struct MissionState;

// The owner's side.
using MissionInitiator =
  caf::typed_actor<caf::reacts_to<Proposal>, caf::reacts_to<Refusal>, caf::reacts_to<Confirm>,
                   caf::reacts_to<InformDone>, caf::reacts_to<Failure>, caf::reacts_to<MissionState>>;

// The robot's side.
using MissionParticipant =
  caf::typed_actor<caf::reacts_to<CallForProposals>, caf::reacts_to<AcceptProposal>, caf::reacts_to<RejectProposal>,
                   caf::reacts_to<StartMission>, caf::reacts_to<CancelMission>, caf::reacts_to<OutcomeAck>,
                   caf::reacts_to<QueryMission>>;

struct CallForProposals {
  MissionOffer offer;
  std::uint32_t auction = 0;   // 1 for the first offer, +1 each time the mission is offered again
  std::string owner_name;
  MissionInitiator owner;
  double bid_window = 0.0;     // [s] proposals arriving later are not considered
  // Some robot of the fleet can never do this kind of mission: a capable robot short of battery for it
  // (calibrated estimates) charges at once rather than take other work meanwhile.
  bool scarce = false;
};

struct Proposal {
  std::string mission;
  std::uint32_t auction = 0;
  std::string bidder_name;
  MissionParticipant bidder;
  double price = 0.0;          // alpha * energy + (1 - alpha) * duration / deadline
  double energy = 0.0;         // [battery %] estimated
  double duration = 0.0;       // [s] estimated
  double wait = 0.0;           // [s] before it could begin: what it holds before (0 with queue 1)
};

// Declines a call for proposals or an award.
struct Refusal {
  std::string mission;
  std::uint32_t auction = 0;
  std::string bidder_name;
  MissionParticipant bidder;
  std::string reason;          // e.g. "busy", "needs 42.00 % of battery, has 35.10 %"
  bool incapable = false;      // never: its model lacks the task, or the offer's filters exclude it
  planning::RefusalKind kind = planning::RefusalKind::other;  // why, as a kind (incapable: kind incapable)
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
  double wait = 0.0;           // [s] until it can begin (the missions it holds before this one); 0: at once
};

struct StartMission {
  std::string mission;
  std::uint32_t auction = 0;
  double begin_by = 0.0;       // [s] simulated: the robot begins it by then or reports Failure(timeout)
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

// The owner booked the outcome: the robot stops repeating it.
struct OutcomeAck {
  std::string mission;
  std::uint32_t auction = 0;
};

struct CancelMission {
  std::string mission;
  std::uint32_t auction = 0;
  FailureReason reason = FailureReason::cancelled;
};

struct QueryMission {
  std::string mission;
  std::uint32_t auction = 0;
  std::string owner_name;
  MissionInitiator owner;      // the (restarted) owner: the robot reports here from now on
};

enum class ExecutionState : std::uint8_t { unknown, reserved, running, succeeded, failed };

struct MissionState {
  std::string mission;
  std::uint32_t auction = 0;
  std::string robot_name;
  ExecutionState state = ExecutionState::unknown;
  FailureReason reason = FailureReason::failure;  // failed
  double execution_time = 0.0;                    // [s] succeeded
};

template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CallForProposals& x) {
  return f(caf::meta::type_name("CallForProposals"), x.offer, x.auction, x.owner_name, x.owner, x.bid_window,
           x.scarce);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Proposal& x) {
  return f(caf::meta::type_name("Proposal"), x.mission, x.auction, x.bidder_name, x.bidder, x.price, x.energy,
           x.duration, x.wait);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, Refusal& x) {
  return f(caf::meta::type_name("Refusal"), x.mission, x.auction, x.bidder_name, x.bidder, x.reason, x.incapable, x.kind);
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
  return f(caf::meta::type_name("Confirm"), x.mission, x.auction, x.executor_name, x.executor, x.energy, x.duration,
           x.wait);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, StartMission& x) {
  return f(caf::meta::type_name("StartMission"), x.mission, x.auction, x.begin_by);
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
typename Inspector::result_type inspect(Inspector& f, OutcomeAck& x) {
  return f(caf::meta::type_name("OutcomeAck"), x.mission, x.auction);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, CancelMission& x) {
  return f(caf::meta::type_name("CancelMission"), x.mission, x.auction, x.reason);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, QueryMission& x) {
  return f(caf::meta::type_name("QueryMission"), x.mission, x.auction, x.owner_name, x.owner);
}
template <class Inspector>
typename Inspector::result_type inspect(Inspector& f, MissionState& x) {
  return f(caf::meta::type_name("MissionState"), x.mission, x.auction, x.robot_name, x.state, x.reason,
           x.execution_time);
}

} // namespace hemuro::proto
