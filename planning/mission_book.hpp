#pragma once
// A mission owner's book: the Contract-Net initiator's side of every mission
// it owns, as a pure state machine (protocols/contract_net.hpp draws it).
// Events come in (a call returns what to do), decisions and timers go out as
// actions for the owner actor to carry out; the book never sends, sleeps or
// reads a clock. Every transition is also a fact (planning/book_fact.hpp),
// which the actor journals, so that a restarted owner rebuilds its book from
// the journal and picks up every open mission where it stood.
//
// Per mission:
//   waiting --due--> announced --round closes, bids--> awarding --Confirm--> executing --InformDone--> completed
//   announced --no bid / no bidder left--> waiting (offered again after the re-offer interval, to twice
//                as many candidates when nobody bid)
//   awarding --Refusal | award window passes--> next candidate; none left --> waiting
//   executing --Failure | watchdog | executor down--> waiting (a reallocation)
//   any open state --absolute deadline--> failed(absolute_deadline);
//   a reallocation past the limit --> failed(retry_limit); cancel --> cancelled.
// A restored book puts announced and awarding missions back to waiting (offered
// again at once, under a new auction number) and asks each executor of an
// executing mission how it stands; after a damaged journal record, also the
// robot that may have taken a mission in the records lost (restore's gaps).

#include "planning/allocation.hpp"
#include "planning/book_fact.hpp"
#include "planning/mission.hpp"
#include "planning/refusal.hpp"

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::planning {

struct BookSettings {
  double bid_window = 5.0;         // [s] proposals are collected this long
  double award_window = 2.0;       // [s] for the winner to confirm
  double reoffer_interval = 5.0;   // [s] before a mission without bids is offered again
  int max_reallocations = 20;      // retry limit: then the mission fails
  double watchdog_grace = 10.0;    // [s] past the relative deadline before the executor is given up
  std::uint32_t offer_to = 0;      // call the k best candidates (the directory's ranking); 0: every robot
  bool close_when_answered = false; // close a round once every robot called has answered (else: the bid window)
  double queue_slack = 30.0;       // [s] a mission queued behind others must begin by start + 2 x wait + this
  int explain_after = 3;           // rounds in a row without a bid before the robots' reasons are recorded
  // [s] how long a mission may go without a bid while no robot called is busy (every one declined it for
  // its battery, its deadline or another reason that waiting on other work does not explain): then it
  // fails (unallocated) with their reasons. 0: no bound.
  double unallocated_wait = 600.0;
  bool sabotage_cancels_repeated_confirm = false;  // tests only: a Confirm that came twice cancels the mission
};

// -- actions: what the owner actor does for the book --

enum class TimerKind : std::uint8_t { announce, close_round, award_window, watchdog, expiry };

// One timer serves every wait that ends at the same instant: announce and award_window timers carry
// no mission (the book knows which waits end then).
struct Timer {
  TimerKind kind = TimerKind::announce;
  double at = 0.0;                  // [s] simulated
  std::string mission;              // watchdog, expiry
  std::uint32_t auction = 0;        // watchdog
  std::uint64_t token = 0;          // close_round: the round
};

// Whom to call for one mission: the k best (0: every robot) that pass its filters, near its first goal.
struct CandidateRequest {
  std::string mission;
  Position near;
  std::vector<Category> categories;
  std::vector<std::string> models;
  std::uint32_t k = 0;
};
struct FindCandidates { std::uint64_t round = 0; std::vector<CandidateRequest> requests; };  // answer: on_candidates
// scarce: some robot of the fleet can never do this kind of mission (AuctionRound::scarce).
struct SendCall { std::string mission; std::uint32_t auction = 0; std::vector<std::string> robots; bool scarce = false; };
struct SendAward { std::string mission; std::uint32_t auction = 0; std::string robot; };
struct SendReject { std::string mission; std::uint32_t auction = 0; std::string robot; };
struct SendStart { std::string mission; std::uint32_t auction = 0; std::string robot; double begin_by = 0.0; };
struct SendCancel { std::string mission; std::uint32_t auction = 0; std::string robot; FailureReason reason{}; };
struct SendAck { std::string mission; std::uint32_t auction = 0; std::string robot; };   // the outcome was booked
struct SendAssign { std::string mission; std::uint32_t auction = 0; std::string robot; bool emergency = false; };
struct SendQuery { std::string mission; std::uint32_t auction = 0; std::string robot; };  // how does it stand?
struct Watch { std::string robot; };      // tell me when it goes down
struct Unwatch { std::string robot; };
// Journal it (synced first when fact.must_sync()), and trace it; `again`: what it records may have been
// traced before (an outcome a restored owner learns again), kept once (protocols/trace.hpp).
struct Record { BookFact fact; bool again = false; };
// A bounded wait of the protocol begins or ends (traced, so that a checker can tell none is left open).
struct Step {
  bool opened = true;
  std::string id;                         // "<mission>#<auction>/<what>[/<candidate>]"
  std::string what;                       // bids | award
  std::string mission;
  std::uint32_t auction = 0;
  std::string robot;                      // award: the candidate
  double bound = 0.0;                     // [s] opened: how long it may last
  std::string outcome;                    // closed: confirmed | refused | timeout | closed | down | ended
};
struct Note { std::string text; };        // a line for the event log
// Why a mission is waiting: every robot's latest refusal (history's mission_unallocated).
struct Unallocated { std::string mission; std::uint32_t auction = 0; int rounds = 0; std::vector<RobotRefusal> refusals; };

using Action = std::variant<Timer, FindCandidates, SendCall, SendAward, SendReject, SendStart, SendCancel, SendAck,
                            SendAssign, SendQuery, Watch, Unwatch, Record, Step, Note, Unallocated>;
using Actions = std::vector<Action>;

// -- what comes in --

struct Proposal {
  std::string mission;
  std::uint32_t auction = 0;
  std::string robot;
  double price = 0.0;
  double energy = 0.0;    // [battery %]
  double duration = 0.0;  // [s]
  double wait = 0.0;      // [s] before it could begin
};

// A robot's answer to SendQuery.
enum class ExecutorState : std::uint8_t { unknown, reserved, running, succeeded, failed };

struct QueryAnswer {
  std::string mission;
  std::uint32_t auction = 0;
  std::string robot;
  ExecutorState state = ExecutorState::unknown;
  FailureReason reason = FailureReason::failure;   // failed
  double execution_time = 0.0;                     // succeeded
};

// The directory's answer for one mission of a round.
struct CallList {
  std::string mission;
  std::vector<Candidate> robots;   // whom to call
  std::uint32_t capable = 0;       // robots that pass its filters, busy or not
};

enum class Phase : std::uint8_t { waiting, announced, awarding, executing, completed, failed, cancelled };
std::string_view to_string(Phase phase);

// Journal records that could not be read (storage/journal.hpp), between facts[after - 1] and facts[after].
struct JournalGap {
  std::size_t after = 0;
  std::uint64_t first = 0, last = 0;   // their record numbers
  std::string where;                   // for the notes: "at byte 10234 (its checksum does not match)"
};

// A mission as the book holds it, for reports and status queries.
struct MissionStatus {
  MissionSpec spec;
  Phase phase = Phase::waiting;
  std::uint32_t auction = 0;       // latest auction number (0: never offered)
  std::string executor;            // current or last executor
  int reallocations = 0;
  std::string end_reason;          // failed / cancelled
};

class MissionBook {
public:
  MissionBook(std::string owner, BookSettings settings, std::shared_ptr<const Allocator> allocator);

  const std::string& owner() const { return owner_; }

  // A new mission (refused when its id is already booked: the reason).
  std::variant<Actions, std::string> submit(const MissionSpec& spec, double now);

  // After a restart: rebuild from the journal's facts, in order, then resume.
  Actions restore(const std::vector<BookFact>& facts, double now);
  // The same from a journal with gaps. A mission whose last fact comes before a gap and that is still
  // open may have advanced in the lost records: the robot its latest auction named (awarded, assigned or
  // started) is asked how it stands (an in_doubt fact, then QueryMission) rather than the mission
  // offered again; the notes name the gap and those missions. A mission whose submission was lost takes
  // its spec from `known` (the scenario's), journaled again; one that `known` lacks cannot be offered
  // again and fails (journal_damaged).
  Actions restore(const std::vector<BookFact>& facts, double now, const std::vector<JournalGap>& gaps,
                  const std::vector<MissionSpec>& known);

  Actions on_timer(const Timer& timer, double now);
  Actions on_candidates(std::uint64_t round, const std::vector<CallList>& lists, double now);
  // Every mission of the round is offered to the robots of `robots` that its filters admit.
  Actions on_candidates(std::uint64_t round, const std::vector<Candidate>& robots, double now);
  Actions on_candidates_failed(std::uint64_t round, const std::string& why, double now);
  Actions on_proposal(const Proposal& proposal, double now);
  // `kind` says why (planning/refusal.hpp): incapable, the robot can never do the mission (the book then
  // counts missions like it scarce); a mission every capable robot refuses for good (incapable or
  // unreachable) fails at once (no_capable_robot).
  Actions on_refusal(const std::string& mission, std::uint32_t auction, const std::string& robot, RefusalKind kind,
                     const std::string& reason, double now);
  Actions on_refusal(const std::string& mission, std::uint32_t auction, const std::string& robot,
                     const std::string& reason, double now, bool incapable = false);
  // Why the mission waits: every robot's latest refusal (empty when it is not waiting for want of bids).
  std::vector<RobotRefusal> refusals(const std::string& mission) const;
  // wait: [s] until the robot can begin it (what it holds before it); 0: at once.
  Actions on_confirm(const std::string& mission, std::uint32_t auction, const std::string& robot, double estimate,
                     double now, double wait = 0.0);
  Actions on_done(const std::string& mission, std::uint32_t auction, const std::string& robot, double execution_time,
                  double now);
  Actions on_failure(const std::string& mission, std::uint32_t auction, const std::string& robot,
                     FailureReason reason, const std::string& detail, double now);
  Actions on_robot_down(const std::string& robot, const std::string& why, double now);
  Actions on_assign_answer(const std::string& mission, std::uint32_t auction, bool accepted,
                           const std::string& reason, double now);
  Actions on_query_answer(const QueryAnswer& answer, double now);
  // Withdraws an open mission (refused, with the reason, when it is unknown or has ended).
  std::variant<Actions, std::string> cancel(const std::string& mission, const std::string& why, double now);

  std::optional<MissionStatus> status(const std::string& mission) const;
  const MissionSpec* spec(const std::string& mission) const;   // null when not booked
  std::vector<MissionStatus> missions() const;   // by id
  std::size_t open_count() const;                // not completed, failed or cancelled

private:
  struct Mission {
    MissionSpec spec;
    Phase phase = Phase::waiting;
    double due = 0.0;
    std::uint32_t auction = 0;
    double first_offered = -1.0;
    double started_at = 0.0;
    double begin_by = 0.0;            // the executor begins it by then (started_at when it runs at once)
    std::uint32_t widen = 0;          // rounds in a row without a bid: calls go to offer_to << widen robots
    std::uint32_t called = 0, answered = 0;  // robots called in this auction, answers (bids, refusals) so far
    std::uint32_t capable = 0;        // robots that pass its filters, as the directory counted them
    std::set<std::string> refused_by; // robots that declined the call of this auction
    int reallocations = 0;
    bool direct = false;              // the current attempt is addTask / addEmergency
    bool assign_tried = false;        // the direct robot declined once: auction from now on
    std::uint64_t round = 0;
    std::vector<Bid> bids;
    std::vector<Bid> candidates;
    std::uint32_t candidate = 0;
    std::string executor;
    std::map<std::uint32_t, std::string> executors;  // auction -> who ran it: a late InformDone still counts
    std::string end_reason;
    bool reconciling = false;         // restored executing: waiting for the executor's answer
    std::map<std::string, RobotRefusal> refusals;  // each robot's latest refusal, since the last bid
    int unbid_rounds = 0;             // rounds in a row that closed without a bid
    double stuck_since = -1.0;        // [s] first round of the rounds in a row with no bid and no busy robot
    std::string explained;            // the reasons last recorded (Unallocated), by robot and kind
  };

  Mission* find(const std::string& id, std::uint32_t auction, Phase phase);
  bool open(const Mission& m) const;
  void fact(Actions& out, BookFact f);
  BookFact base_fact(BookFact::Kind kind, const Mission& m, double now) const;
  void note(Actions& out, std::string text) const;
  void schedule_announce(Actions& out, double at, double now);
  void wait_and_reoffer(Actions& out, Mission& m, double now, const std::string& why);
  void announce_due(Actions& out, double now);
  void close_round(Actions& out, std::uint64_t round, double now);
  void award_next(Actions& out, Mission& m, double now);
  void start(Actions& out, Mission& m, const std::string& robot, double estimate, double now, bool emergency);
  void complete(Actions& out, Mission& m, std::uint32_t auction, const std::string& robot, double execution_time,
                double now);
  void reoffer_waiting_now(Actions& out, double now);
  void reallocate(Actions& out, Mission& m, FailureReason reason, const std::string& detail, double now);
  void give_up(Actions& out, Mission& m, std::string_view reason, const std::string& detail, double now);
  void release_executor(Actions& out, Mission& m);
  void open_award(Actions& out, const Mission& m);
  void close_award(Actions& out, const Mission& m, const std::string& outcome);
  void close_bids(Actions& out, const Mission& m, const std::string& outcome);
  void apply(const BookFact& f);
  void arm_expiry(Actions& out, const Mission& m);
  void make_waiting(Mission& m, double due);
  void arm_award(Actions& out, const Mission& m, double now);
  void awards_due(Actions& out, double now);
  void answered(Actions& out, Mission& m, double now);
  // A round closed without a bid for `m`: explain, give up, or wait.
  bool without_bids(Actions& out, Mission& m, double now);
  std::vector<Mission*> take_round(std::uint64_t round);  // its missions still announced; the round is closed
  std::uint32_t call_size(const Mission& m) const;

  std::string owner_;
  BookSettings settings_;
  std::shared_ptr<const Allocator> allocator_;
  std::map<std::string, Mission> missions_;
  std::set<double> scheduled_;             // announce timers armed
  std::multimap<double, std::string> due_; // waiting missions by due time (stale entries skipped)
  std::map<std::uint64_t, std::vector<std::string>> round_members_;  // open rounds
  std::set<double> award_timers_;          // award-window timers armed
  struct AwardWait { std::string mission; std::uint32_t auction = 0; std::uint32_t candidate = 0; };
  std::multimap<double, AwardWait> award_waits_;  // open award windows by their end
  std::map<std::string, int> watched_;     // robot -> executing missions it holds
  std::uint64_t arrivals_ = 0;
  // Robots that said they can never do missions of a kind (task and filters), learnt from refusals.
  std::map<std::string, std::set<std::string>> incapable_;
  std::uint64_t rounds_ = 0;
};

} // namespace hemuro::planning
