#include "actors/mission_owner.hpp"

#include "actors/supervisor.hpp"
#include "history/mission_goals.hpp"
#include "history/refusals.hpp"
#include "protocols/task_module.hpp"
#include "storage/journal.hpp"

#include <caf/atom.hpp>

#include <functional>
#include <map>

namespace hemuro::actors {

namespace {

using timer_atom = caf::atom_constant<caf::atom("booktimer")>;
using refresh_atom = caf::atom_constant<caf::atom("refresh")>;

using OwnerIface = proto::MissionOwner::extend_with<proto::FaultTarget>::extend<
  caf::reacts_to<timer_atom, std::uint8_t, std::string, std::uint32_t, std::uint64_t, double>,
  caf::reacts_to<refresh_atom>>;

using planning::BookFact;

history::Event history_of(const BookFact& f, const std::string& owner) {
  using K = BookFact::Kind;
  history::Event e;
  e.mission = f.mission;
  e.auction = f.auction;
  e.owner = owner;
  e.robot = f.robot;
  e.reason = f.reason;
  e.detail = f.detail;
  e.value = f.value;
  switch (f.kind) {
    case K::submitted:
      e.kind = history::Kind::mission_submitted;
      e.name = f.spec.offer.task;
      e.value = f.spec.offer.deadline;
      e.detail = history::goals_detail(f.spec.offer.goals);
      break;
    case K::offered: e.kind = history::Kind::mission_offered; break;
    case K::awarded: e.kind = history::Kind::mission_awarded; break;
    case K::started: e.kind = history::Kind::mission_started; break;
    case K::reallocated: e.kind = history::Kind::mission_reallocated; break;
    case K::completed: e.kind = history::Kind::mission_completed; break;
    case K::failed: e.kind = history::Kind::mission_failed; break;
    case K::cancelled: e.kind = history::Kind::mission_cancelled; break;
    case K::in_doubt: break;  // the owner's own bookkeeping: not in the history
  }
  return e;
}

planning::BookSettings with_sabotage(planning::BookSettings s, const Sabotage& sabotage) {
  s.sabotage_cancels_repeated_confirm = sabotage.owner_cancels_repeated_confirm;
  return s;
}

proto::MissionEntry entry_of(const planning::MissionStatus& s) {
  return {s.spec, std::string{planning::to_string(s.phase)}, s.auction, s.executor, s.reallocations, s.end_reason};
}

class MissionOwner : public ActorBase<OwnerIface> {
public:
  MissionOwner(caf::actor_config& cfg, Environment env, OwnerConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::owner, config.name), config_(std::move(config)),
      book_(config_.name, with_sabotage(config_.auction, run_context().sabotage), config_.allocator) {}

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& down) { on_down(down); });
    if (run_context().journals) journal_ = run_context().journals->open(owner_actor_name(agent()));
    start_book();
    register_with_directory();
    return {
      [this](const proto::Proposal& p) {
        robots_[p.bidder_name] = caf::actor_cast<caf::actor>(p.bidder);
        carry_out(book_.on_proposal({p.mission, p.auction, p.bidder_name, p.price, p.energy, p.duration, p.wait}, now()));
      },
      [this](const proto::Refusal& r) {
        carry_out(book_.on_refusal(r.mission, r.auction, r.bidder_name,
                                   r.incapable ? planning::RefusalKind::incapable : r.kind, r.reason, now()));
      },
      [this](const proto::Confirm& c) {
        robots_[c.executor_name] = caf::actor_cast<caf::actor>(c.executor);
        carry_out(book_.on_confirm(c.mission, c.auction, c.executor_name, c.duration, now(), c.wait));
      },
      [this](const proto::InformDone& d) {
        carry_out(book_.on_done(d.mission, d.auction, d.executor_name, d.execution_time, now()));
      },
      [this](const proto::Failure& f) {
        carry_out(book_.on_failure(f.mission, f.auction, f.executor_name, f.reason, f.detail, now()));
      },
      [this](const proto::MissionState& s) {
        carry_out(book_.on_query_answer({s.mission, s.auction, s.robot_name,
                                         static_cast<planning::ExecutorState>(s.state), s.reason, s.execution_time},
                                        now()));
      },
      [this](const proto::SubmitMission& m) -> proto::IntakeAnswer {
        auto r = book_.submit(m.spec, now());
        if (auto* why = std::get_if<std::string>(&r)) return {m.spec.offer.mission, false, *why};
        carry_out(std::get<planning::Actions>(r));
        return {m.spec.offer.mission, true, {}};
      },
      [this](const proto::WithdrawMission& w) -> proto::IntakeAnswer {
        auto r = book_.cancel(w.mission, w.reason.empty() ? "withdrawn" : w.reason, now());
        if (auto* why = std::get_if<std::string>(&r)) return {w.mission, false, *why};
        carry_out(std::get<planning::Actions>(r));
        return {w.mission, true, {}};
      },
      [this](const proto::ListMissions&) {
        std::vector<proto::MissionEntry> out;
        for (const auto& s : book_.missions()) out.push_back(entry_of(s));
        return out;
      },
      [](const proto::InjectFault& f) { crash(f); },
      [this](timer_atom, std::uint8_t kind, const std::string& mission, std::uint32_t auction, std::uint64_t token,
             double at) {
        carry_out(book_.on_timer({static_cast<planning::TimerKind>(kind), at, mission, auction, token}, now()));
      },
      [this](refresh_atom) {
        register_with_directory();
        retry_lookups();
      },
    };
  }

private:
  proto::MissionOwner self_handle() { return caf::actor_cast<proto::MissionOwner>(this); }
  proto::MissionInitiator initiator() { return caf::actor_cast<proto::MissionInitiator>(this); }

  // A first start books the scenario's missions; a restart replays the journal first.
  void start_book() {
    std::vector<BookFact> facts;
    std::vector<planning::JournalGap> gaps;
    if (journal_) read_journal(facts, gaps);
    const bool restarted = !facts.empty() || !gaps.empty();
    const bool forgets = restarted && run_context().sabotage.owner_forgets_missions;
    if (restarted) {
      if (forgets) facts = forget_open(std::move(facts));
      // The submissions and ends again, before anything else: an owner on a node that was lost may have
      // journaled them and gone before their traces left the process (the recorder keeps them only if
      // it lacks them, so the run's progress neither waits for them until max_time nor counts twice).
      using K = BookFact::Kind;
      for (const auto& f : facts)
        if (f.kind == K::submitted || f.kind == K::completed || f.kind == K::failed || f.kind == K::cancelled)
          trace(history_of(f, agent()), true);
      carry_out(book_.restore(facts, now(), gaps, config_.missions));
    }
    for (const auto& spec : config_.missions) {
      if (book_.status(spec.offer.mission) || forgets) continue;
      auto r = book_.submit(spec, now());
      if (auto* actions = std::get_if<planning::Actions>(&r)) carry_out(*actions);
    }
  }

  // The journal's facts, and the gaps where records could not be read (damaged, or not a fact). A
  // header that cannot be read is a permanent fault: no restart would read it either.
  void read_journal(std::vector<BookFact>& facts, std::vector<planning::JournalGap>& gaps) {
    storage::JournalRecovery journal;
    try {
      journal = journal_->recover();
    } catch (const storage::JournalHeaderError& e) {
      throw PermanentFault(e.what());
    }
    auto damage = journal.damage.begin();
    for (std::size_t i = 0; i <= journal.records.size(); ++i) {
      for (; damage != journal.damage.end() && damage->after == i; ++damage)
        gaps.push_back({facts.size(), damage->first, damage->last,
                        "at byte " + std::to_string(damage->offset) + " (" + damage->what + ")"});
      if (i == journal.records.size()) break;
      auto f = planning::decode(journal.records[i]);
      if (auto* why = std::get_if<std::string>(&f)) {
        say("Journal record " + std::to_string(i + 1) + " is no fact I can read (" + *why + "); skipping it");
        gaps.push_back({facts.size(), i + 1, i + 1, "(unreadable fact)"});
      } else {
        facts.push_back(std::get<BookFact>(std::move(f)));
      }
    }
    for (const auto& d : journal.damage) say("My journal's " + storage::describe(d) + " is damaged; skipping it");
    if (!journal.kept_aside.empty())
      say("The damaged journal is kept as " + journal.kept_aside.filename().string() + "; its " +
          std::to_string(journal.records.size()) + " intact records are written in its place and replayed");
    if (journal.torn_bytes) say("The journal's last record was torn (an unfinished write); it was cut off");
  }

  // Sabotage: keeps only the missions that had ended.
  static std::vector<BookFact> forget_open(std::vector<BookFact> facts) {
    std::set<std::string> ended;
    for (const auto& f : facts)
      if (f.kind == BookFact::Kind::completed || f.kind == BookFact::Kind::failed || f.kind == BookFact::Kind::cancelled)
        ended.insert(f.mission);
    std::erase_if(facts, [&](const BookFact& f) { return !ended.count(f.mission); });
    return facts;
  }

  void register_with_directory() {
    request(services().directory, after(config_.refresh_period), proto::RegisterOwner{{agent(), self_handle()}})
      .then([](bool) {}, [](const caf::error&) {});
    delayed_send(this, after(config_.refresh_period), refresh_atom::value);
  }

  // -- carrying out the book's decisions --

  void carry_out(const planning::Actions& actions) {
    for (const auto& action : actions) std::visit([this](const auto& a) { act(a); }, action);
  }

  void act(const planning::Timer& t) {
    delayed_send(this, after(t.at - now()), timer_atom::value, static_cast<std::uint8_t>(t.kind), t.mission, t.auction,
                 t.token, t.at);
  }

  void act(const planning::FindCandidates& f) {
    const std::uint64_t round = f.round;
    proto::FindCandidates query;
    query.queries.reserve(f.requests.size());
    for (const auto& r : f.requests) query.queries.push_back({r.mission, r.near, r.categories, r.models, r.k});
    request(services().directory, after(config_.auction.bid_window), std::move(query))
      .then(
        [this, round](const std::vector<proto::CandidateList>& found) {
          std::vector<planning::CallList> lists;
          lists.reserve(found.size());
          for (const auto& l : found) {
            planning::CallList list{l.mission, {}, l.capable};
            for (const auto& r : l.robots) {
              robots_[r.name] = caf::actor_cast<caf::actor>(r.robot);
              list.robots.push_back({r.name, r.category, r.model});
            }
            lists.push_back(std::move(list));
          }
          carry_out(book_.on_candidates(round, lists, now()));
        },
        [this, round](const caf::error& err) { carry_out(book_.on_candidates_failed(round, to_string(err), now())); });
  }

  const proto::MissionOffer* offer(const std::string& mission) const {
    const auto* spec = book_.spec(mission);
    return spec ? &spec->offer : nullptr;
  }

  void act(const planning::SendCall& c) {
    const auto* o = offer(c.mission);
    if (!o) return;
    const proto::CallForProposals cfp{*o, c.auction, agent(), initiator(), config_.auction.bid_window, c.scarce};
    for (const auto& robot : c.robots) tell(robot_handle(robot), cfp);
  }

  void act(const planning::SendAward& a) {
    if (const auto* o = offer(a.mission))
      tell(robot_handle(a.robot), proto::AcceptProposal{*o, a.auction, agent(), initiator()});
  }
  void act(const planning::SendReject& r) { tell(robot_handle(r.robot), proto::RejectProposal{r.mission, r.auction}); }
  void act(const planning::SendStart& s) {
    tell(robot_handle(s.robot), proto::StartMission{s.mission, s.auction, s.begin_by});
  }
  void act(const planning::SendCancel& c) {
    with_robot(c.robot, [this, c](const proto::RobotPublic& r) { tell(r, proto::CancelMission{c.mission, c.auction, c.reason}); });
  }
  void act(const planning::SendAck& a) {
    with_robot(a.robot, [this, a](const proto::RobotPublic& r) { tell(r, proto::OutcomeAck{a.mission, a.auction}); });
  }
  void act(const planning::SendQuery& q) {
    with_robot(
      q.robot,
      [this, q](const proto::RobotPublic& r) { tell(r, proto::QueryMission{q.mission, q.auction, agent(), initiator()}); },
      [this, q] { carry_out(book_.on_robot_down(q.robot, "not in the directory", now())); }, robot_lookup_attempts);
  }

  void act(const planning::SendAssign& a) {
    const auto* o = offer(a.mission);
    if (!o) return;
    const proto::MissionOffer mission_offer = *o;
    auto refused = [this, a](const std::string& why) {
      carry_out(book_.on_assign_answer(a.mission, a.auction, false, why, now()));
    };
    with_robot(
      a.robot,
      [this, a, mission_offer, refused](const proto::RobotPublic& r) {
        if (a.emergency) {
          tell(r, proto::AddEmergency{mission_offer, a.auction, agent(), initiator()});
          carry_out(book_.on_assign_answer(a.mission, a.auction, true, {}, now()));
          return;
        }
        const proto::TaskModule tm = r;
        request(tm, after(config_.auction.award_window), proto::AddTask{mission_offer, a.auction, agent(), initiator()})
          .then(
            [this, a](const proto::TaskAck& ack) {
              carry_out(book_.on_assign_answer(a.mission, a.auction, ack.accepted, ack.reason, now()));
            },
            [refused](const caf::error& err) { refused(to_string(err)); });
      },
      [refused] { refused("not in the directory"); });
  }

  void act(const planning::Watch& w) {
    with_robot(
      w.robot, [this](const proto::RobotPublic& r) { monitor(r); },
      [this, w] { carry_out(book_.on_robot_down(w.robot, "not in the directory", now())); }, robot_lookup_attempts);
  }
  void act(const planning::Unwatch& u) {
    if (auto it = robots_.find(u.robot); it != robots_.end()) demonitor(it->second.address());
  }

  void act(const planning::Record& r) {
    if (journal_) journal_->append(planning::encode(r.fact), r.fact.must_sync());
    if (r.fact.kind != BookFact::Kind::in_doubt) trace(history_of(r.fact, agent()), r.again);
  }

  void act(const planning::Step& s) {
    history::Event e;
    e.kind = s.opened ? history::Kind::step_opened : history::Kind::step_closed;
    e.name = s.id;
    e.reason = s.opened ? s.what : s.outcome;
    e.mission = s.mission;
    e.auction = s.auction;
    e.owner = agent();
    e.robot = s.robot;
    e.value = s.bound;
    trace(std::move(e));
  }

  void act(const planning::Note& n) { say(n.text); }

  void act(const planning::Unallocated& u) {
    history::Event e;
    e.kind = history::Kind::mission_unallocated;
    e.mission = u.mission;
    e.auction = u.auction;
    e.owner = agent();
    e.value = u.rounds;
    e.detail = history::refusals_detail(u.refusals);
    trace(std::move(e));
  }

  // -- robots by name --

  proto::RobotPublic robot_handle(const std::string& name) const {
    auto it = robots_.find(name);
    return it == robots_.end() ? proto::RobotPublic{} : caf::actor_cast<proto::RobotPublic>(it->second);
  }

  // A lookup of a robot this owner holds no handle of, asked of the directory up to `attempts` times
  // (one per refresh period): a restarted directory learns the robots again from their status reports,
  // so a robot it does not list yet, or a directory that is down, is not yet a robot that is down.
  struct Lookup {
    std::string robot;
    std::function<void(const proto::RobotPublic&)> found;
    std::function<void()> missing;
    int attempts = 1;
  };

  // Calls `found` with the robot's handle, asking the directory when this owner does not know it,
  // and `missing` when `attempts` lookups did not find it.
  template <class Found, class Missing = void (*)()>
  void with_robot(const std::string& name, Found found, Missing missing = [] {}, int attempts = 1) {
    look_up(Lookup{name, std::move(found), std::move(missing), attempts});
  }

  void look_up(Lookup lookup) {
    if (auto h = robot_handle(lookup.robot)) return lookup.found(h);
    request(services().directory, after(config_.auction.award_window), proto::FindRobots{})
      .then(
        [this, lookup](const std::vector<proto::RobotEntry>& robots) mutable {
          for (const auto& r : robots) robots_[r.name] = caf::actor_cast<caf::actor>(r.robot);
          if (auto h = robot_handle(lookup.robot)) lookup.found(h);
          else look_up_later(std::move(lookup));
        },
        [this, lookup](const caf::error&) mutable { look_up_later(std::move(lookup)); });
  }

  void look_up_later(Lookup lookup) {
    if (--lookup.attempts <= 0) return lookup.missing();
    pending_lookups_.push_back(std::move(lookup));
  }

  void retry_lookups() {
    for (auto& lookup : std::exchange(pending_lookups_, {})) look_up(std::move(lookup));
  }

  void on_down(const caf::down_msg& down) {
    for (auto it = robots_.begin(); it != robots_.end(); ++it) {
      if (it->second.address() != down.source) continue;
      const std::string name = it->first;
      robots_.erase(it);
      carry_out(book_.on_robot_down(name, to_string(down.reason), now()));
      return;
    }
  }

  void release_handles() override {
    robots_.clear();
    pending_lookups_.clear();
  }

  OwnerConfig config_;
  planning::MissionBook book_;
  std::map<std::string, caf::actor> robots_;   // the latest handle of each robot, by name
  std::shared_ptr<storage::Journal> journal_;
  std::vector<Lookup> pending_lookups_;  // retried at the next refresh
  static constexpr int robot_lookup_attempts = 3;  // before a robot the directory does not list counts as down
};

} // namespace

proto::MissionOwner spawn_mission_owner(caf::actor_system& sys, Environment env, OwnerConfig config) {
  return spawn_counted<MissionOwner>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
