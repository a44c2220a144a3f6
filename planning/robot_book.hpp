#pragma once
// A robot's book: the Contract-Net participant's side of every mission the
// robot is offered (protocols/contract_net.hpp draws the conversation), the
// work it holds and runs, and where that work meets its charging, as a pure
// state machine like the owner's MissionBook (planning/mission_book.hpp).
// Events come in, decisions, messages and timers go out as actions for the
// robot agent to carry out; the book never sends, sleeps or reads a clock.
// What the robot runs and reports is journaled (planning/work_log.hpp), so a
// restarted agent rebuilds what it owes its owners.
//
// The robot's side of a mission:
//   (call) --incapable | busy | priced, no--> Refusal(kind, reason)
//   (call) --priced, yes--> Proposal
//   available --award, re-priced ok--> reserved --start--> executing --ended--> available
//   reserved --no start within twice the award window--> available, Failure(no_start) to the owner
// Repeated messages change nothing: a repeated award of what it runs or owes, a repeated start, a repeated
// cancel or acknowledgement.
//   executing --ended--> the outcome is kept and reported every report period until OutcomeAck
//   executing --cancel--> aborted (nothing reported: the owner withdrew it)
//   executing --battery manager asks to charge--> Failure(low_battery), then the charging sequence
//   executing --emergency--> Failure(preempted), then the emergency
//   any --battery at 0 %--> out of service (failure): what it held is given back
// With a queue (`queue` > 1) the robot bids while it works: confirmed missions wait behind the
// running one and begin in order, or are reported Failure(timeout) when they cannot begin in time.
// Idle and short of battery for the work it declined (calibrated estimates, and always for a UAV), it
// asks its battery manager to charge between missions.
// A UAV never stays in the air without a job: whenever it is airborne and holds nothing to fly (its
// mission ended or was given back in the air, its agent restarted in the air), it lands: at its
// charging spot when its charging sequence runs and the spot is in reach, else at the nearest safe
// landing place in reach (its base, a spot that charges it), else at once where it is (an emergency
// landing). A landing that fails (a stalled body) is tried again after `landing_retry`.

#include "planning/bid_rules.hpp"
#include "planning/mission_book.hpp"
#include "planning/path_oracle.hpp"
#include "planning/refusal.hpp"
#include "planning/robot_model.hpp"
#include "planning/robot_status.hpp"
#include "planning/work_log.hpp"
#include "planning/work_queue.hpp"

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::planning {

// What does not change about the robot.
struct RobotSelf {
  std::string name;
  std::shared_ptr<const RobotModel> model;  // with the estimates it bids on (calibrated or the thesis's)
  Position base;                            // where goToBasis returns [m]
  std::shared_ptr<const PathOracle> oracle; // leg lengths without asking the world; null: the bidder asks it
  // UAVs: where it may come down safely (its base, the spots that charge it), nearest first when chosen.
  std::vector<Goal> landing_places;
};

struct RobotBookSettings {
  int queue = 1;                    // missions it may hold (running, reserved, queued); 1 = the thesis's rule
  double award_window = 2.0;        // [s] a reservation lapses after twice this without StartMission
  double shortage_wait = 5.0;       // [s] idle and short for declined work: how long before it charges
  double report_period = 3.0;       // [s] between reports of an unacknowledged outcome
  int max_reports = 200;            // then the outcome is given up (the owner's watchdog decides)
  double landing_reserve = 2.0;     // [battery %] a landing place is in reach when it leaves this much
  double landing_retry = 2.0;       // [s] after a landing that failed (a stalled body), before trying again
  BidParams bid;
  bool sabotage_completes_twice = false;  // tests only: a completed mission runs once more
  bool sabotage_gives_up_silently = false;  // tests only: a lapsed reservation is not reported
  bool sabotage_stays_airborne = false;     // tests only: a UAV with nothing to fly hovers
  bool sabotage_ignores_reach = false;      // tests only: a UAV flies to a spot out of its reach
};

// The robot's blackboard as the book keeps it: what it reports of itself.
struct RobotView {
  RobotStatus status = RobotStatus::available;
  Position position;              // [m] world frame
  double yaw = 0.0;               // [rad]
  bool airborne = false;
  double battery = 100.0;         // [%]
  bool charge_pending = false;    // a charging auction or reservation is under way: no new bids
  std::string mission;            // running or reserved, "" when none
  bool accepting = true;          // it takes new work now, or into its queue
  double free_at = 0.0;           // [s] simulated: when it expects to have done what it holds
  double time = 0.0;              // [s] simulated, of the last change
};

// A charging spot the battery manager reserved: where the charging sequence goes.
struct ChargeTicket {
  std::string request;
  std::string spot;               // "Station/Spot"
  Position position;              // [m]
};

// What the bidder module answers when the book cannot price a leg itself.
struct BidderAnswer {
  bool answered = true;           // false: the bidder did not answer (`refusal` says why)
  bool propose = false;
  std::string refusal;
  RefusalKind kind = RefusalKind::other;
  double energy = 0.0;            // [battery %]
  double duration = 0.0;          // [s]
  Position end;                   // [m] where the plan leaves the robot
  double short_of_battery = 0.0;  // [battery %]
};

namespace robot {

enum class TimerKind : std::uint8_t { unlock, report, shortage, landing };
struct Timer { TimerKind kind{}; double at = 0.0; std::string mission; std::uint32_t auction = 0; };

// To owners. `delay` [s]: the bid latency, after which the message leaves.
struct SendProposal { std::string owner, mission; std::uint32_t auction = 0; double price = 0, energy = 0, duration = 0, wait = 0, delay = 0; };
struct SendRefusal { std::string owner, mission; std::uint32_t auction = 0; RefusalKind kind{}; std::string reason; double delay = 0; };
struct SendConfirm { std::string owner, mission; std::uint32_t auction = 0; double energy = 0, duration = 0, wait = 0; };
struct SendDone { std::string owner, mission; std::uint32_t auction = 0; double execution_time = 0; };
// owner "": to whoever sent the event being handled (a StartMission the robot holds no reservation for).
struct SendFailure { std::string owner, mission; std::uint32_t auction = 0; FailureReason reason{}; std::string detail; };
struct SendState { std::string owner, mission; std::uint32_t auction = 0; ExecutorState state{}; FailureReason reason{}; double execution_time = 0; };
struct AnswerTask { std::uint64_t token = 0; std::string mission; bool accepted = false; std::string reason; };
// Look the owner up in the directory (it may have restarted), then call report_outcome.
struct FindOwner { std::string owner, mission; std::uint32_t auction = 0; };
// To the executor.
struct Execute { MissionOffer offer; std::uint32_t auction = 0; bool charging = false; ChargeTicket ticket; RobotView from; };
struct Abort { std::string mission; FailureReason reason{}; std::string detail; };
struct ChargingDone { std::string request; bool full = false; std::string reason; };
// To the battery manager.
struct MissionEnergy { double remaining = 0, wanted = 0; };
struct Docked { std::string request; };
struct CancelCharge { std::string request, reason; };
// To the bidder: price `offer` from `from`; its answer comes back through on_bidder(token, ...).
struct AskBidder { std::uint64_t token = 0; MissionOffer offer; RobotView from; double bound = 0; };
// Records.
struct Journal { WorkRecord record; };
struct Began { std::string mission; std::uint32_t auction = 0; std::string owner, task; };   // owner "": its own job
struct Ended { std::string mission; std::uint32_t auction = 0; std::string owner; bool ok = false; FailureReason reason{}; std::string detail; double took = 0; };
struct StatusChanged { RobotStatus status{}; std::string mission; };
struct Lapsed { std::string mission; std::uint32_t auction = 0; std::string owner; };  // a reservation without start
struct Publish { RobotView view; };   // the blackboard changed: tell the status reporter
// Nothing it could fly to was in reach (history's out_of_reach): `needed` [battery %] to the nearest.
struct OutOfReach { double battery = 0, needed = 0; std::string detail; };
struct Note { std::string text; bool debug = false; };

using Action = std::variant<Timer, SendProposal, SendRefusal, SendConfirm, SendDone, SendFailure, SendState, AnswerTask,
                            FindOwner, Execute, Abort, ChargingDone, MissionEnergy, Docked, CancelCharge, AskBidder,
                            Journal, Began, Ended, StatusChanged, Lapsed, Publish, OutOfReach, Note>;
using Actions = std::vector<Action>;

} // namespace robot

// A call for proposals as the book needs it.
struct Call {
  MissionOffer offer;
  std::uint32_t auction = 0;
  std::string owner;
  double bid_window = 5.0;        // [s]
  bool scarce = false;            // some robot of the fleet can never do this kind
};

class RobotBook {
public:
  RobotBook(RobotSelf self, RobotBookSettings settings, RobotView initial);

  const RobotSelf& self() const { return self_; }
  // The blackboard as of now (accepting and free_at computed).
  RobotView view(double now) const;

  // A restarted agent: what it was running is lost (reported failed), what it reported and was not
  // acknowledged is reported again.
  robot::Actions recover(const std::vector<WorkRecord>& records, double now);

  // -- the world --
  robot::Actions on_attached(const Position& position, double yaw, bool airborne, double battery, double now);
  robot::Actions on_motion(const Position& position, double yaw, bool airborne, double now);

  // -- owners (Contract-Net and the task module) --
  // `latency` [s]: the bid latency the agent drew for this call.
  robot::Actions on_call(const Call& call, double latency, double now);
  robot::Actions on_award(const MissionOffer& offer, std::uint32_t auction, const std::string& owner, double now);
  robot::Actions on_start(const std::string& mission, std::uint32_t auction, double begin_by, double now);
  robot::Actions on_cancel(const std::string& mission, std::uint32_t auction, FailureReason reason, double now);
  robot::Actions on_ack(const std::string& mission, std::uint32_t auction);
  robot::Actions on_query(const std::string& mission, std::uint32_t auction, const std::string& owner);
  // addTask: answered with AnswerTask{token}.
  robot::Actions on_add_task(std::uint64_t token, const MissionOffer& offer, std::uint32_t auction,
                             const std::string& owner, double now);
  robot::Actions on_emergency(const MissionOffer& offer, std::uint32_t auction, const std::string& owner, double now);

  // -- modules --
  robot::Actions on_bidder(std::uint64_t token, const BidderAnswer& answer, double now);
  robot::Actions on_progress(const std::string& mission, double remaining_energy, bool docking, double now);
  // `airborne`: where the executor left the robot (a landing's end is on the ground), when it says.
  robot::Actions on_ended(const std::string& mission, bool ok, FailureReason reason, const std::string& detail,
                          double took, double now, std::optional<bool> airborne = std::nullopt);
  robot::Actions on_battery(double level, bool charge_pending, double now);
  robot::Actions on_charge_needed(const ChargeTicket& ticket, double battery, const std::string& reason, double now);
  robot::Actions on_charge_finished(const std::string& request, bool full, double battery, double now);
  // The spot's ChargeComplete (the battery manager gets it too).
  robot::Actions on_charge_complete(const std::string& request, bool full, const std::string& reason);
  robot::Actions on_executor_restarted(const std::string& why, double now);
  robot::Actions on_battery_restarted();

  // -- timers and the owner lookup --
  robot::Actions on_timer(const robot::Timer& timer, double now);
  // The robot does not answer (a mute fault): a report timer only re-arms.
  robot::Actions postpone(const robot::Timer& timer, double now);
  robot::Actions report_outcome(const std::string& mission, std::uint32_t auction, double now);

  // -- what it holds, for tests and the agent --
  bool holds(const std::string& mission, std::uint32_t auction) const;   // reserved, running or queued
  bool owes(const std::string& mission, std::uint32_t auction) const;    // an unacknowledged outcome
  std::size_t held() const;
  bool can_take_work() const;

private:
  enum class JobKind { auctioned, direct, emergency, charging, landing };

  struct Job {
    JobKind kind = JobKind::auctioned;
    MissionOffer offer;
    std::uint32_t auction = 0;
    std::string owner;
    ChargeTicket ticket;             // charging only
    bool cancelled_by_owner = false;
    bool repeat = false;             // sabotage: the second run of a completed mission
  };

  // The estimates of a job the robot holds (what its queue and its bids are priced from).
  struct Planned {
    double duration = 0.0;           // [s]
    double energy = 0.0;             // [battery %]
    Position end;                    // [m] where it leaves the robot
  };

  struct Queued {
    Job job;
    Planned plan;
    double begin_by = 0.0;           // [s] simulated
  };

  // A price for an offer, from where the robot's schedule ends.
  struct Quote {
    bool propose = false;
    std::string refusal;
    RefusalKind kind = RefusalKind::other;
    double price = 0.0, energy = 0.0, duration = 0.0, wait = 0.0;
    double short_of_battery = 0.0;   // [%] refused for the battery: what the offer needs
    Planned plan;
  };

  struct Outcome {
    WorkRecord record;               // kind ended
    int reports = 0;
  };

  // What to do once an offer is priced (at once, or when the bidder answers).
  struct PriceFor {
    enum class Purpose { call, award, task } purpose = Purpose::call;
    Call call;                       // call: the call; award, task: its offer, auction and owner
    double latency = 0.0;            // call
    std::uint64_t token = 0;         // task
    ScheduleEnd end;                 // where the schedule ended when the bidder was asked
  };

  using Key = std::pair<std::string, std::uint32_t>;
  using Out = robot::Actions;

  void note(Out& out, std::string text) const;
  void publish(Out& out, double now) const;
  void set_status(Out& out, RobotStatus s, double now);
  void journal(Out& out, const WorkRecord& r) const;
  bool has_owner(const Job& job) const;
  static bool holds_mission(const std::optional<Job>& job);
  ScheduleEnd schedule_end(double now) const;
  RobotView start_view(const ScheduleEnd& end) const;
  std::optional<std::string> incapable_of(const MissionOffer& offer) const;
  std::optional<Quote> quote(const MissionOffer& offer, double now) const;
  Quote decide(const Estimate& est, const ScheduleEnd& end, double deadline, const Position& finish) const;
  void price(Out& out, PriceFor what, double bound, double now);
  void priced(Out& out, const PriceFor& what, const Quote& q, double now);
  std::string busy_reason() const;
  void refuse(Out& out, const std::string& owner, const std::string& mission, std::uint32_t auction, RefusalKind kind,
              std::string why, double delay = 0.0) const;
  void note_shortage(Out& out, const Quote& q, bool scarce, const std::string& mission, double now);
  void on_shortage(Out& out, double now);
  void unlock(Out& out, const std::string& mission, std::uint32_t auction, double now);
  void queue_first(Out& out, Job job, FailureReason reason, const std::string& why, double now);
  void run(Out& out, Job job, Planned plan, bool journaled, double now);
  void keep_outcome(const WorkRecord& r);
  void report(Out& out, const Job& job, bool ok, FailureReason reason, const std::string& detail, double took,
              double now);
  void send_outcome(Out& out, const Key& key, double now);
  void report_again(Out& out, const std::string& mission, std::uint32_t auction, double now);
  void run_next(Out& out, double now);
  void return_queue(Out& out, FailureReason reason, const std::string& why, double now);
  void redirect_for_charging(Out& out, double now);
  void deplete(Out& out, double now);
  bool idle_in_the_air() const;
  double landing_energy(const MissionOffer& offer) const;
  std::optional<Goal> nearest_landing_in_reach() const;
  double nearest_landing_energy() const;
  void come_down(Out& out, double now);

  RobotSelf self_;
  RobotBookSettings settings_;
  RobotView view_;
  std::optional<Job> reserved_;
  std::optional<Job> running_;
  std::optional<Job> next_;
  std::deque<Queued> queue_;             // confirmed and started, behind the running job
  Planned reserved_plan_, running_plan_;
  double running_since_ = 0.0;           // [s] when the running job began
  double running_energy_left_ = 0.0;     // [battery %] its latest estimate
  double bid_at_ = -1.0;                 // [s] the robot's latest proposal
  double shortage_ = 0.0;                // [%] the least work declined for the battery since the last ask
  double short_at_ = -1.0;               // [s] when it last declined for the battery
  bool shortage_pending_ = false;
  bool saving_for_scarce_ = false;       // short for a scarce mission: no other work until it charges
  std::map<Key, Outcome> unacked_;
  std::map<Key, WorkRecord> acknowledged_;  // booked outcomes: a restored owner may ask again
  std::map<std::uint64_t, PriceFor> pricing_;  // asked of the bidder, by token
  std::uint64_t tokens_ = 0;
  bool landing_retry_armed_ = false;
};

} // namespace hemuro::planning
