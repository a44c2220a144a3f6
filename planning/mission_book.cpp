#include "planning/mission_book.hpp"

#include "planning/number_text.hpp"

#include <algorithm>
#include <cstdio>

namespace hemuro::planning {

namespace {

std::string seconds(double v) { return number_text(v, "%g") + " s"; }

// Missions of one kind are those a robot can do or not alike: the same task and filters.
std::string kind_of(const MissionSpec& spec) {
  std::string kind = spec.offer.task;
  for (auto c : spec.offer.categories) kind += std::string{"|"} + std::string{to_string(c)};
  for (const auto& m : spec.offer.models) kind += "|" + m;
  return kind;
}

std::string describe(const MissionOffer& o) {
  std::string goals;
  for (const auto& g : o.goals) goals += (goals.empty() ? "" : " -> ") + (g.name.empty() ? std::string{"(x,y)"} : g.name);
  return o.task + (goals.empty() ? "" : ": " + goals) + ", deadline " + seconds(o.deadline);
}

constexpr double epsilon = 1e-9;

std::string step_id(const std::string& mission, std::uint32_t auction, const std::string& what) {
  return mission + "#" + std::to_string(auction) + "/" + what;
}

bool expired(const MissionSpec& spec, double now) { return spec.expires_at > 0 && now + epsilon >= spec.expires_at; }

} // namespace

std::string_view to_string(Phase phase) {
  switch (phase) {
    case Phase::waiting: return "waiting";
    case Phase::announced: return "announced";
    case Phase::awarding: return "awarding";
    case Phase::executing: return "executing";
    case Phase::completed: return "completed";
    case Phase::failed: return "failed";
    case Phase::cancelled: return "cancelled";
  }
  return "?";
}

MissionBook::MissionBook(std::string owner, BookSettings settings, std::shared_ptr<const Allocator> allocator)
  : owner_(std::move(owner)), settings_(settings), allocator_(std::move(allocator)) {}

// -- helpers --

MissionBook::Mission* MissionBook::find(const std::string& id, std::uint32_t auction, Phase phase) {
  auto it = missions_.find(id);
  if (it == missions_.end() || it->second.auction != auction || it->second.phase != phase) return nullptr;
  return &it->second;
}

bool MissionBook::open(const Mission& m) const {
  return m.phase != Phase::completed && m.phase != Phase::failed && m.phase != Phase::cancelled;
}

BookFact MissionBook::base_fact(BookFact::Kind kind, const Mission& m, double now) const {
  BookFact f;
  f.kind = kind;
  f.time = now;
  f.mission = m.spec.offer.mission;
  f.auction = m.auction;
  return f;
}

void MissionBook::fact(Actions& out, BookFact f) { out.emplace_back(Record{std::move(f)}); }

void MissionBook::note(Actions& out, std::string text) const { out.emplace_back(Note{std::move(text)}); }

void MissionBook::schedule_announce(Actions& out, double at, double now) {
  const double t = std::max(at, now);
  if (!scheduled_.insert(t).second) return;
  out.emplace_back(Timer{TimerKind::announce, t, {}, 0, 0});
}

void MissionBook::arm_expiry(Actions& out, const Mission& m) {
  if (m.spec.expires_at > 0) out.emplace_back(Timer{TimerKind::expiry, m.spec.expires_at, m.spec.offer.mission, 0, 0});
}

void MissionBook::make_waiting(Mission& m, double due) {
  m.phase = Phase::waiting;
  m.due = due;
  due_.emplace(due, m.spec.offer.mission);
}

void MissionBook::wait_and_reoffer(Actions& out, Mission& m, double now, const std::string& why) {
  note(out, why + "; offering it again in " + seconds(settings_.reoffer_interval));
  make_waiting(m, now + settings_.reoffer_interval);
  schedule_announce(out, m.due, now);
}

std::uint32_t MissionBook::call_size(const Mission& m) const {
  if (settings_.offer_to == 0) return 0;
  constexpr std::uint32_t most = 1u << 20;
  const std::uint64_t k = std::uint64_t{settings_.offer_to} << std::min<std::uint32_t>(m.widen, 20);
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(k, most));
}

void MissionBook::arm_award(Actions& out, const Mission& m, double now) {
  const double at = now + settings_.award_window;
  award_waits_.emplace(at, AwardWait{m.spec.offer.mission, m.auction, m.candidate});
  if (award_timers_.insert(at).second) out.emplace_back(Timer{TimerKind::award_window, at, {}, 0, 0});
}

void MissionBook::awards_due(Actions& out, double now) {
  award_timers_.erase(award_timers_.begin(), award_timers_.upper_bound(now + epsilon));
  std::vector<AwardWait> due;
  const auto end = award_waits_.upper_bound(now + epsilon);
  for (auto it = award_waits_.begin(); it != end; ++it) due.push_back(std::move(it->second));
  award_waits_.erase(award_waits_.begin(), end);
  for (const auto& w : due) {
    Mission* m = find(w.mission, w.auction, Phase::awarding);
    if (!m || m->direct || m->candidate != w.candidate) continue;
    note(out, w.mission + ": no confirmation from " + m->candidates[m->candidate].bidder + " within " +
                seconds(settings_.award_window));
    close_award(out, *m, "timeout");
    ++m->candidate;
    award_next(out, *m, now);
  }
}

void MissionBook::answered(Actions& out, Mission& m, double now) {
  if (!settings_.close_when_answered || m.answered < m.called) return;
  auto members = round_members_.find(m.round);
  if (members == round_members_.end()) return;
  for (const auto& id : members->second) {
    auto it = missions_.find(id);
    if (it == missions_.end()) continue;
    const Mission& other = it->second;
    if (other.phase == Phase::announced && other.round == m.round && other.answered < other.called) return;
  }
  close_round(out, m.round, now);
}

void MissionBook::open_award(Actions& out, const Mission& m) {
  const std::string& robot = m.candidates[m.candidate].bidder;
  out.emplace_back(Step{true, step_id(m.spec.offer.mission, m.auction, "award/" + std::to_string(m.candidate)), "award",
                        m.spec.offer.mission, m.auction, robot, settings_.award_window, {}});
}

void MissionBook::close_award(Actions& out, const Mission& m, const std::string& outcome) {
  if (m.phase != Phase::awarding || m.direct || m.candidate >= m.candidates.size()) return;
  out.emplace_back(Step{false, step_id(m.spec.offer.mission, m.auction, "award/" + std::to_string(m.candidate)),
                        "award", m.spec.offer.mission, m.auction, m.candidates[m.candidate].bidder, 0.0, outcome});
}

void MissionBook::close_bids(Actions& out, const Mission& m, const std::string& outcome) {
  if (m.phase != Phase::announced) return;
  out.emplace_back(Step{false, step_id(m.spec.offer.mission, m.auction, "bids"), "bids", m.spec.offer.mission,
                        m.auction, {}, 0.0, outcome});
}

void MissionBook::release_executor(Actions& out, Mission& m) {
  auto it = watched_.find(m.executor);
  if (it == watched_.end()) return;
  if (--it->second == 0) {
    watched_.erase(it);
    out.emplace_back(Unwatch{m.executor});
  }
}

// -- submission and restore --

std::variant<Actions, std::string> MissionBook::submit(const MissionSpec& spec, double now) {
  const std::string& id = spec.offer.mission;
  if (id.empty()) return std::string{"a mission needs an id"};
  if (missions_.count(id)) return "mission '" + id + "' is already booked by " + owner_;
  Actions out;
  Mission& m = missions_[id];
  m.spec = spec;
  make_waiting(m, spec.offer_at);
  BookFact f = base_fact(BookFact::Kind::submitted, m, now);
  f.spec = spec;
  fact(out, std::move(f));
  arm_expiry(out, m);
  schedule_announce(out, spec.offer_at, now);
  return out;
}

void MissionBook::apply(const BookFact& f) {
  using K = BookFact::Kind;
  if (f.kind == K::submitted) {
    if (!missions_.count(f.mission)) {
      Mission& m = missions_[f.mission];
      m.spec = f.spec;
      m.due = f.spec.offer_at;
    }
    return;
  }
  auto it = missions_.find(f.mission);
  if (it == missions_.end()) return;
  Mission& m = it->second;
  m.auction = std::max(m.auction, f.auction);
  switch (f.kind) {
    case K::submitted: break;
    case K::offered:
      if (m.first_offered < 0) m.first_offered = f.time;
      m.phase = Phase::announced;
      break;
    case K::awarded: m.phase = Phase::awarding; break;
    case K::started:
      m.phase = Phase::executing;
      m.executor = f.robot;
      m.executors[f.auction] = f.robot;
      m.started_at = f.time;
      m.begin_by = std::max(f.time, f.begin_by);
      break;
    case K::reallocated:
      ++m.reallocations;
      m.phase = Phase::waiting;
      break;
    case K::completed:
      m.phase = Phase::completed;
      m.executor = f.robot;
      break;
    case K::failed:
      m.phase = Phase::failed;
      m.end_reason = f.reason;
      break;
    case K::cancelled:
      m.phase = Phase::cancelled;
      m.end_reason = "cancelled";
      break;
    case K::in_doubt:
      m.phase = Phase::executing;
      m.executor = f.robot;
      m.executors[f.auction] = f.robot;
      m.started_at = m.begin_by = f.time;
      break;
  }
}

Actions MissionBook::restore(const std::vector<BookFact>& facts, double now) { return restore(facts, now, {}, {}); }

namespace {

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string records_text(const JournalGap& g) {
  return (g.first == g.last ? "record " + std::to_string(g.first)
                            : "records " + std::to_string(g.first) + "-" + std::to_string(g.last)) +
         (g.where.empty() ? "" : " " + g.where);
}

} // namespace

Actions MissionBook::restore(const std::vector<BookFact>& facts, double now, const std::vector<JournalGap>& gaps,
                             const std::vector<MissionSpec>& known) {
  using K = BookFact::Kind;
  Actions out;
  // Submissions first: a submission journaled again after a damaged record comes after the mission's facts.
  for (const auto& f : facts)
    if (f.kind == K::submitted) apply(f);
  std::map<std::string, std::size_t> last_fact;    // by mission: the index of its last fact
  std::map<std::string, std::string> may_run_on;   // by mission: the robot its latest auction named
  std::set<std::string> spec_lost;                 // missions whose submission nobody can tell again
  for (std::size_t i = 0; i < facts.size(); ++i) {
    const BookFact& f = facts[i];
    if (!missions_.count(f.mission)) {  // its submission was in a gap
      const auto spec = std::find_if(known.begin(), known.end(),
                                     [&](const MissionSpec& k) { return k.offer.mission == f.mission; });
      Mission& m = missions_[f.mission];
      if (spec != known.end()) {
        m.spec = *spec;
        BookFact again = base_fact(K::submitted, m, now);
        again.spec = *spec;
        out.emplace_back(Record{std::move(again), true});
        note(out, f.mission + "'s submission was in a damaged record: booked again as the scenario declares it");
      } else {
        m.spec.offer.mission = f.mission;
        spec_lost.insert(f.mission);
      }
      m.due = m.spec.offer_at;
    }
    apply(f);
    last_fact[f.mission] = i;
    if (f.kind == K::awarded || f.kind == K::started || f.kind == K::in_doubt || (f.kind == K::offered && !f.robot.empty()))
      may_run_on[f.mission] = f.robot;
    else if (f.kind == K::offered || f.kind == K::reallocated)
      may_run_on.erase(f.mission);
  }
  // A mission is in doubt at the first gap after its last fact, if it is still open.
  std::vector<std::vector<std::string>> asked(gaps.size()), reoffered(gaps.size());
  std::vector<std::string> asked_robots_of(gaps.size());
  for (auto& [id, m] : missions_) {
    if (!open(m)) continue;
    const std::size_t last = last_fact.count(id) ? last_fact[id] : 0;
    const auto gap = std::find_if(gaps.begin(), gaps.end(), [&](const JournalGap& g) { return g.after > last; });
    if (gap == gaps.end()) continue;
    const auto g = static_cast<std::size_t>(gap - gaps.begin());
    const auto robot = may_run_on.find(id);
    if (spec_lost.count(id) || robot == may_run_on.end()) {
      reoffered[g].push_back(id);
      continue;
    }
    asked[g].push_back(id);
    if (m.phase != Phase::executing) {  // it may have started in the records lost
      BookFact f = base_fact(K::in_doubt, m, now);
      f.robot = robot->second;
      apply(f);
      fact(out, std::move(f));
    }
  }
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    std::string text = "Journal " + records_text(gaps[g]) + " damaged: ";
    if (asked[g].empty() && reoffered[g].empty()) text += "every mission open then has later records";
    if (!asked[g].empty()) text += "missions " + listed(asked[g]) + " may have advanced; asking their executors";
    if (!reoffered[g].empty())
      text += std::string{asked[g].empty() ? "" : "; "} + "missions " + listed(reoffered[g]) +
              " may have advanced but had no executor yet";
    note(out, text);
  }
  for (const auto& id : spec_lost) {
    Mission& m = missions_[id];
    if (!open(m)) continue;
    give_up(out, m, journal_damaged, "its submission was in a damaged journal record and the scenario does not "
                                     "declare it: it cannot be offered again", now);
  }
  std::size_t open_missions = 0, executing = 0;
  for (auto& [id, m] : missions_) {
    if (!open(m)) continue;
    ++open_missions;
    arm_expiry(out, m);
    if (m.phase == Phase::executing) {
      ++executing;
      m.reconciling = true;
      if (watched_[m.executor]++ == 0) out.emplace_back(Watch{m.executor});
      out.emplace_back(SendQuery{id, m.auction, m.executor});
      const double watchdog = m.begin_by + m.spec.offer.deadline + settings_.watchdog_grace;
      out.emplace_back(Timer{TimerKind::watchdog, std::max(now, watchdog), id, m.auction, 0});
      continue;
    }
    // What was in flight is offered again at once, under a new auction number.
    make_waiting(m, std::max(m.spec.offer_at, now));
    schedule_announce(out, m.due, now);
  }
  note(out, "Restored " + std::to_string(missions_.size()) + " mission(s) from the journal: " +
              std::to_string(open_missions) + " open, of which " + std::to_string(executing) + " executing");
  return out;
}

// -- timers --

Actions MissionBook::on_timer(const Timer& t, double now) {
  Actions out;
  switch (t.kind) {
    case TimerKind::announce:
      scheduled_.erase(scheduled_.begin(), scheduled_.upper_bound(now + epsilon));
      announce_due(out, now);
      break;
    case TimerKind::close_round: close_round(out, t.token, now); break;
    case TimerKind::award_window: awards_due(out, now); break;
    case TimerKind::watchdog: {
      Mission* m = find(t.mission, t.auction, Phase::executing);
      if (!m) break;
      note(out, t.mission + ": no report from " + m->executor + " past its deadline; withdrawing it");
      out.emplace_back(SendCancel{t.mission, t.auction, m->executor, FailureReason::owner_timeout});
      reallocate(out, *m, FailureReason::owner_timeout, "watchdog", now);
      break;
    }
    case TimerKind::expiry: {
      auto it = missions_.find(t.mission);
      if (it == missions_.end() || !open(it->second)) break;
      give_up(out, it->second, absolute_deadline, "past its absolute deadline at " + seconds(it->second.spec.expires_at),
              now);
      break;
    }
  }
  return out;
}

void MissionBook::announce_due(Actions& out, double now) {
  std::set<std::string> due_ids;  // by id, as the book has always offered them
  const auto end = due_.upper_bound(now + epsilon);
  for (auto it = due_.begin(); it != end; ++it) due_ids.insert(std::move(it->second));
  due_.erase(due_.begin(), end);
  std::vector<Mission*> round;
  for (const auto& id : due_ids) {
    auto found = missions_.find(id);
    if (found == missions_.end()) continue;
    Mission& m = found->second;
    if (m.phase != Phase::waiting || m.due > now + epsilon) continue;
    if (expired(m.spec, now)) {
      give_up(out, m, absolute_deadline, "past its absolute deadline at " + seconds(m.spec.expires_at), now);
      continue;
    }
    if (!m.spec.assign.empty() && !m.assign_tried) {
      ++m.auction;
      m.phase = Phase::awarding;
      m.direct = true;
      m.executor.clear();
      BookFact f = base_fact(BookFact::Kind::offered, m, now);
      f.robot = m.spec.assign;
      fact(out, std::move(f));
      note(out, (m.spec.emergency ? "Emergency " : "Assigning mission ") + id + " (" + describe(m.spec.offer) + ") to " +
                  m.spec.assign);
      out.emplace_back(SendAssign{id, m.auction, m.spec.assign, m.spec.emergency});
      continue;
    }
    round.push_back(&m);
  }
  if (round.empty()) return;
  const std::uint64_t round_id = ++rounds_;
  FindCandidates find{round_id, {}};
  auto& members = round_members_[round_id];
  for (Mission* m : round) {
    ++m->auction;
    if (m->first_offered < 0) m->first_offered = now;
    m->phase = Phase::announced;
    m->round = round_id;
    m->direct = false;
    m->bids.clear();
    m->refused_by.clear();
    m->candidates.clear();
    m->candidate = 0;
    m->called = m->answered = 0;
    m->executor.clear();
    const MissionOffer& o = m->spec.offer;
    members.push_back(o.mission);
    find.requests.push_back({o.mission, o.goals.empty() ? Position{} : o.goals.front().position, o.categories,
                             o.models, call_size(*m)});
  }
  out.emplace_back(std::move(find));
}

Actions MissionBook::on_candidates(std::uint64_t round, const std::vector<Candidate>& robots, double now) {
  std::vector<CallList> lists;
  if (auto members = round_members_.find(round); members != round_members_.end())
    for (const auto& id : members->second) lists.push_back({id, robots, static_cast<std::uint32_t>(robots.size())});
  return on_candidates(round, lists, now);
}

Actions MissionBook::on_candidates(std::uint64_t round, const std::vector<CallList>& lists, double now) {
  Actions out;
  bool any = false;
  auto members = round_members_.find(round);
  if (members == round_members_.end()) return out;
  std::map<std::string, const CallList*> by_mission;
  for (const auto& l : lists) by_mission.emplace(l.mission, &l);
  for (const auto& id : members->second) {
    auto found = missions_.find(id);
    if (found == missions_.end()) continue;
    Mission& m = found->second;
    if (m.phase != Phase::announced || m.round != round) continue;
    any = true;
    SendCall call{id, m.auction, {}, false};
    if (auto it = incapable_.find(kind_of(m.spec)); it != incapable_.end() && !it->second.empty()) call.scarce = true;
    if (auto l = by_mission.find(id); l != by_mission.end()) {
      m.capable = l->second->capable;
      for (const auto& r : l->second->robots)
        if (offer_admits(m.spec.offer, r)) call.robots.push_back(r.name);
    }
    m.called = static_cast<std::uint32_t>(call.robots.size());
    m.answered = 0;
    BookFact f = base_fact(BookFact::Kind::offered, m, now);
    f.value = static_cast<double>(call.robots.size());
    fact(out, std::move(f));
    const std::size_t n = call.robots.size();
    note(out, "Offering mission " + id + " (" + describe(m.spec.offer) + ") to " + std::to_string(n) + " robot" +
                (n == 1 ? "" : "s") + (m.auction > 1 ? ", auction " + std::to_string(m.auction) : ""));
    out.emplace_back(std::move(call));
    out.emplace_back(Step{true, step_id(id, m.auction, "bids"), "bids", id, m.auction, {}, settings_.bid_window, {}});
  }
  if (!any) return out;
  out.emplace_back(Timer{TimerKind::close_round, now + settings_.bid_window, {}, 0, round});
  if (settings_.close_when_answered) {
    // A round where nobody was called closes at once.
    for (const auto& id : members->second) {
      auto found = missions_.find(id);
      if (found != missions_.end() && found->second.phase == Phase::announced && found->second.round == round) {
        answered(out, found->second, now);
        break;
      }
    }
  }
  return out;
}

std::vector<MissionBook::Mission*> MissionBook::take_round(std::uint64_t round) {
  std::vector<Mission*> out;
  auto listed = round_members_.find(round);
  if (listed == round_members_.end()) return out;
  const std::vector<std::string> ids = std::move(listed->second);
  round_members_.erase(listed);
  for (const auto& id : ids)
    if (auto found = missions_.find(id);
        found != missions_.end() && found->second.phase == Phase::announced && found->second.round == round)
      out.push_back(&found->second);
  return out;
}

Actions MissionBook::on_candidates_failed(std::uint64_t round, const std::string& why, double now) {
  Actions out;
  note(out, "The directory did not answer (" + why + ")");
  for (Mission* m : take_round(round))
    wait_and_reoffer(out, *m, now, "Mission " + m->spec.offer.mission + " not offered");
  return out;
}

// -- the auction --

Actions MissionBook::on_proposal(const Proposal& p, double now) {
  Actions out;
  Mission* m = find(p.mission, p.auction, Phase::announced);
  if (!m) {
    out.emplace_back(SendReject{p.mission, p.auction, p.robot});
    return out;
  }
  // A robot's bid counts once: a repeated proposal changes nothing.
  if (std::any_of(m->bids.begin(), m->bids.end(), [&](const Bid& b) { return b.bidder == p.robot; })) return out;
  m->bids.push_back(Bid{p.mission, p.robot, p.price, p.energy, p.duration, arrivals_++, p.wait});
  ++m->answered;
  answered(out, *m, now);
  return out;
}

void MissionBook::close_round(Actions& out, std::uint64_t round_id, double now) {
  AuctionRound round;
  std::vector<Mission*> members;
  for (Mission* open : take_round(round_id)) {
    Mission& m = *open;
    const std::string& id = m.spec.offer.mission;
    if (expired(m.spec, now)) {
      give_up(out, m, absolute_deadline, "past its absolute deadline at " + seconds(m.spec.expires_at), now);
      continue;
    }
    close_bids(out, m, "closed");
    members.push_back(&m);
    round.missions.push_back(id);
    round.waiting[id] = now - m.first_offered;
    round.capable[id] = m.capable;
    if (auto it = incapable_.find(kind_of(m.spec)); it != incapable_.end() && !it->second.empty()) round.scarce.insert(id);
    round.bids.insert(round.bids.end(), m.bids.begin(), m.bids.end());
  }
  if (members.empty()) return;
  const Ranking ranking = allocator_->rank(round);
  for (Mission* m : members) {
    const std::string& id = m->spec.offer.mission;
    m->candidates = ranking.at(id);
    m->candidate = 0;
    if (m->bids.empty() && settings_.offer_to > 0 && m->widen < 20) ++m->widen;
    if (!m->bids.empty()) {
      m->unbid_rounds = 0;
      m->stuck_since = -1.0;
      m->refusals.clear();
      m->explained.clear();
    } else if (without_bids(out, *m, now)) {
      continue;
    }
    if (m->candidates.empty()) {
      wait_and_reoffer(out, *m, now,
                       m->bids.empty() ? "No bids for mission " + id
                                       : "Mission " + id + ": its " + std::to_string(m->bids.size()) +
                                           " bidder(s) were given other missions of the round");
      continue;
    }
    m->phase = Phase::awarding;
    award_next(out, *m, now);
  }
}

bool MissionBook::without_bids(Actions& out, Mission& m, double now) {
  const std::string& id = m.spec.offer.mission;
  ++m.unbid_rounds;
  std::vector<RobotRefusal> reasons;
  bool busy = false, forever = !m.refusals.empty();
  for (const auto& [robot, r] : m.refusals) {
    reasons.push_back(r);
    busy = busy || r.kind == RefusalKind::busy;
    forever = forever && permanent(r.kind);
  }
  if (reasons.empty())
    reasons.push_back({"-", RefusalKind::other,
                       m.capable > 0 ? "none of the " + std::to_string(m.capable) + " robots that pass its filters is in service"
                                     : "no robot passes its filters"});
  std::string kinds, summary;
  for (const auto& r : reasons) {
    kinds += r.robot + ":" + std::string{to_string(r.kind)} + " ";
    summary += (summary.empty() ? "" : "; ") + (r.robot == "-" ? r.reason : r.robot + ": " + r.reason);
  }
  // Every robot that passes its filters refused it for good: no robot of the fleet can ever do it.
  if (forever && m.capable > 0 && m.refusals.size() >= m.capable) {
    out.emplace_back(Unallocated{id, m.auction, m.unbid_rounds, reasons});
    give_up(out, m, no_capable_robot, "no robot can do it: " + summary, now);
    return true;
  }
  // Busy robots will be free again; anything else (a refusal, or nobody in service to call) is no progress.
  if (busy) m.stuck_since = -1.0;
  else if (m.stuck_since < 0) m.stuck_since = now;
  if (m.unbid_rounds >= settings_.explain_after && kinds != m.explained) {
    m.explained = kinds;
    out.emplace_back(Unallocated{id, m.auction, m.unbid_rounds, reasons});
    // Waiting for busy robots is the queue at work: the event log tells only of other waits.
    if (!busy || !std::all_of(reasons.begin(), reasons.end(), [](const RobotRefusal& r) { return r.kind == RefusalKind::busy; }))
      note(out, "Mission " + id + " has had no bid for " + std::to_string(m.unbid_rounds) + " rounds: " + summary);
  }
  if (settings_.unallocated_wait > 0 && m.stuck_since >= 0 && now - m.stuck_since >= settings_.unallocated_wait - epsilon) {
    out.emplace_back(Unallocated{id, m.auction, m.unbid_rounds, reasons});
    give_up(out, m, unallocated, "no bid for " + seconds(now - m.stuck_since) + " while no robot was busy: " + summary,
            now);
    return true;
  }
  return false;
}

std::vector<RobotRefusal> MissionBook::refusals(const std::string& mission) const {
  std::vector<RobotRefusal> out;
  auto it = missions_.find(mission);
  if (it == missions_.end() || it->second.unbid_rounds == 0) return out;
  for (const auto& [robot, r] : it->second.refusals) out.push_back(r);
  return out;
}

void MissionBook::award_next(Actions& out, Mission& m, double now) {
  const std::string& id = m.spec.offer.mission;
  if (m.candidate >= m.candidates.size()) return wait_and_reoffer(out, m, now, "No bidder left for mission " + id);
  const Bid& bid = m.candidates[m.candidate];
  note(out, "Mission " + id + ": " + std::to_string(m.bids.size()) + " bid" + (m.bids.size() == 1 ? "" : "s") +
              "; awarding " + bid.bidder + " (price " + number_text(bid.price, "%.4f") + ")");
  BookFact f = base_fact(BookFact::Kind::awarded, m, now);
  f.robot = bid.bidder;
  f.value = bid.price;
  fact(out, std::move(f));
  out.emplace_back(SendAward{id, m.auction, bid.bidder});
  open_award(out, m);
  arm_award(out, m, now);
}

Actions MissionBook::on_refusal(const std::string& mission, std::uint32_t auction, const std::string& robot,
                                const std::string& reason, double now, bool incapable) {
  return on_refusal(mission, auction, robot, incapable ? RefusalKind::incapable : RefusalKind::other, reason, now);
}

Actions MissionBook::on_refusal(const std::string& mission, std::uint32_t auction, const std::string& robot,
                                RefusalKind kind, const std::string& reason, double now) {
  Actions out;
  if (kind == RefusalKind::incapable)
    if (auto it = missions_.find(mission); it != missions_.end()) incapable_[kind_of(it->second.spec)].insert(robot);
  if (Mission* called = find(mission, auction, Phase::announced)) {
    if (!called->refused_by.insert(robot).second ||
        std::any_of(called->bids.begin(), called->bids.end(), [&](const Bid& b) { return b.bidder == robot; }))
      return out;
    called->refusals[robot] = RobotRefusal{robot, kind, reason};
    ++called->answered;
    answered(out, *called, now);
    return out;
  }
  Mission* m = find(mission, auction, Phase::awarding);
  if (!m || m->direct || m->candidates[m->candidate].bidder != robot) return out;
  note(out, mission + ": " + robot + " declined the award (" + reason + ")");
  close_award(out, *m, "refused");
  ++m->candidate;
  award_next(out, *m, now);
  return out;
}

Actions MissionBook::on_confirm(const std::string& mission, std::uint32_t auction, const std::string& robot,
                                double estimate, double now, double wait) {
  Actions out;
  Mission* m = find(mission, auction, Phase::awarding);
  if (!m || m->direct || m->candidates[m->candidate].bidder != robot) {
    // A Confirm that came twice: the mission runs on that robot under that auction (or it ran it to its end).
    if (auto it = missions_.find(mission); it != missions_.end() && !settings_.sabotage_cancels_repeated_confirm) {
      const Mission& held = it->second;
      const auto ran = held.executors.find(auction);
      if (ran != held.executors.end() && ran->second == robot &&
          ((held.phase == Phase::executing && held.auction == auction) || held.phase == Phase::completed))
        return out;
    }
    out.emplace_back(SendCancel{mission, auction, robot, FailureReason::cancelled});
    return out;
  }
  close_award(out, *m, "confirmed");
  std::set<std::string> others;
  for (const auto& bid : m->bids)
    if (bid.bidder != robot) others.insert(bid.bidder);
  for (const auto& other : others) out.emplace_back(SendReject{mission, auction, other});
  m->begin_by = wait > 0 ? now + 2.0 * wait + settings_.queue_slack : now;
  start(out, *m, robot, estimate, now, false);
  out.emplace_back(SendStart{mission, auction, robot, m->begin_by});
  return out;
}

void MissionBook::start(Actions& out, Mission& m, const std::string& robot, double estimate, double now,
                        bool emergency) {
  m.phase = Phase::executing;
  m.executor = robot;
  m.executors[m.auction] = robot;
  m.started_at = now;
  m.begin_by = std::max(now, m.begin_by);
  m.reconciling = false;
  m.widen = 0;
  if (watched_[robot]++ == 0) out.emplace_back(Watch{robot});
  BookFact f = base_fact(BookFact::Kind::started, m, now);
  f.robot = robot;
  f.value = estimate;
  if (m.begin_by > now) f.begin_by = m.begin_by;
  fact(out, std::move(f));
  note(out, "Mission " + m.spec.offer.mission + (emergency ? " runs as an emergency on " : " starts on ") + robot +
              (estimate > 0 ? " (estimated " + number_text(estimate, "%.1f") + " s)" : ""));
  out.emplace_back(Timer{TimerKind::watchdog, m.begin_by + m.spec.offer.deadline + settings_.watchdog_grace,
                         m.spec.offer.mission, m.auction, 0});
}

// -- direct assignment --

Actions MissionBook::on_assign_answer(const std::string& mission, std::uint32_t auction, bool accepted,
                                      const std::string& reason, double now) {
  Actions out;
  Mission* m = find(mission, auction, Phase::awarding);
  if (!m || !m->direct) return out;
  if (accepted) {
    m->begin_by = now;
    start(out, *m, m->spec.assign, 0.0, now, m->spec.emergency);
    return out;
  }
  note(out, mission + ": " + m->spec.assign + " cannot take it (" + reason + "); auctioning it instead");
  m->assign_tried = true;
  make_waiting(*m, now);
  schedule_announce(out, now, now);
  return out;
}

// -- outcomes --

void MissionBook::complete(Actions& out, Mission& m, std::uint32_t auction, const std::string& robot,
                           double execution_time, double now) {
  if (m.phase == Phase::executing) release_executor(out, m);
  close_bids(out, m, "ended");
  m.phase = Phase::completed;
  m.executor = robot;
  BookFact f = base_fact(BookFact::Kind::completed, m, now);
  f.auction = auction;
  f.robot = robot;
  f.value = execution_time;
  fact(out, std::move(f));
  out.emplace_back(SendAck{m.spec.offer.mission, auction, robot});
  note(out, "Mission " + m.spec.offer.mission + " completed by " + robot + " in " + number_text(execution_time, "%.1f") + " s");
  if (settings_.close_when_answered) reoffer_waiting_now(out, now);
}

// A robot just became free: when rounds close once answered, the missions waiting to be offered again
// are offered now, not at their re-offer time (those not offered yet keep their offer time).
void MissionBook::reoffer_waiting_now(Actions& out, double now) {
  std::vector<std::string> later;
  for (auto it = due_.upper_bound(now + epsilon); it != due_.end(); ++it) later.push_back(it->second);
  bool any = false;
  for (const auto& id : later) {
    auto found = missions_.find(id);
    if (found == missions_.end()) continue;
    Mission& m = found->second;
    if (m.phase != Phase::waiting || m.auction == 0 || m.due <= now + epsilon) continue;
    m.due = now;
    due_.emplace(now, id);  // its later entry is skipped as stale
    any = true;
  }
  if (any) schedule_announce(out, now, now);
}

Actions MissionBook::on_done(const std::string& mission, std::uint32_t auction, const std::string& robot,
                             double execution_time, double now) {
  Actions out;
  auto it = missions_.find(mission);
  if (it == missions_.end()) {
    note(out, robot + " reports mission " + mission + " done, which " + owner_ + " does not hold");
    out.emplace_back(SendAck{mission, auction, robot});
    return out;
  }
  Mission& m = it->second;
  if (!open(m)) {
    out.emplace_back(SendAck{mission, auction, robot});  // a repeated report
    return out;
  }
  if (m.phase == Phase::executing && m.auction == auction && m.executor == robot) {
    complete(out, m, auction, robot, execution_time, now);
    return out;
  }
  auto earlier = m.executors.find(auction);
  if (earlier != m.executors.end() && earlier->second == robot) {
    // An executor that was given up on finished after all: the work is done.
    if (m.phase == Phase::executing)
      out.emplace_back(SendCancel{mission, m.auction, m.executor, FailureReason::cancelled});
    else if (m.phase == Phase::awarding && !m.direct && m.candidate < m.candidates.size()) {
      out.emplace_back(SendCancel{mission, m.auction, m.candidates[m.candidate].bidder, FailureReason::cancelled});
      close_award(out, m, "ended");
    }
    note(out, "Mission " + mission + ": " + robot + " finished it under auction " + std::to_string(auction));
    complete(out, m, auction, robot, execution_time, now);
    return out;
  }
  out.emplace_back(SendAck{mission, auction, robot});
  return out;
}

Actions MissionBook::on_failure(const std::string& mission, std::uint32_t auction, const std::string& robot,
                                FailureReason reason, const std::string& detail, double now) {
  Actions out;
  out.emplace_back(SendAck{mission, auction, robot});
  Mission* m = find(mission, auction, Phase::executing);
  if (!m || m->executor != robot) return out;
  note(out, "Mission " + mission + ": " + robot + " reports " + std::string{to_string(reason)} +
              (detail.empty() ? "" : " (" + detail + ")"));
  reallocate(out, *m, reason, detail, now);
  return out;
}

Actions MissionBook::on_robot_down(const std::string& robot, const std::string& why, double now) {
  Actions out;
  for (auto& [id, m] : missions_) {
    if (m.phase == Phase::executing && m.executor == robot) {
      note(out, "Mission " + id + ": its executor " + robot + " went down");
      reallocate(out, m, FailureReason::executor_lost, why, now);
    } else if (m.phase == Phase::awarding && !m.direct && m.candidate < m.candidates.size() &&
               m.candidates[m.candidate].bidder == robot) {
      note(out, id + ": " + robot + " went down before confirming");
      close_award(out, m, "down");
      ++m.candidate;
      award_next(out, m, now);
    }
  }
  return out;
}

Actions MissionBook::on_query_answer(const QueryAnswer& a, double now) {
  Actions out;
  Mission* m = find(a.mission, a.auction, Phase::executing);
  if (!m || m->executor != a.robot || !m->reconciling) return out;
  m->reconciling = false;
  switch (a.state) {
    case ExecutorState::running: note(out, a.mission + ": " + a.robot + " is still running it"); break;
    case ExecutorState::reserved:
      note(out, a.mission + ": " + a.robot + " was never told to start; starting it");
      out.emplace_back(SendStart{a.mission, a.auction, a.robot, m->begin_by});
      break;
    case ExecutorState::succeeded: complete(out, *m, a.auction, a.robot, a.execution_time, now); break;
    case ExecutorState::failed: reallocate(out, *m, a.reason, "reported when the owner asked after its restart", now); break;
    case ExecutorState::unknown:
      reallocate(out, *m, FailureReason::executor_lost, a.robot + " does not know the mission", now);
      break;
  }
  // An end learnt after a restart may have been traced before the owner went down (or its record was lost).
  for (auto& action : out)
    if (auto* r = std::get_if<Record>(&action); r && (r->fact.kind == BookFact::Kind::completed ||
                                                        r->fact.kind == BookFact::Kind::failed))
      r->again = true;
  return out;
}

void MissionBook::reallocate(Actions& out, Mission& m, FailureReason reason, const std::string& detail, double now) {
  release_executor(out, m);
  ++m.reallocations;
  BookFact f = base_fact(BookFact::Kind::reallocated, m, now);
  f.robot = m.executor;
  f.reason = std::string{to_string(reason)};
  f.detail = detail;
  fact(out, std::move(f));
  m.phase = Phase::waiting;  // before give_up: nobody runs it any more
  m.begin_by = 0.0;
  if (m.reallocations > settings_.max_reallocations)
    return give_up(out, m, retry_limit, "more than " + std::to_string(settings_.max_reallocations) + " reallocations",
                   now);
  if (expired(m.spec, now))
    return give_up(out, m, absolute_deadline, "past its absolute deadline at " + seconds(m.spec.expires_at), now);
  note(out, "Offering mission " + m.spec.offer.mission + " again (reallocation " + std::to_string(m.reallocations) + ")");
  make_waiting(m, now);
  schedule_announce(out, now, now);
}

void MissionBook::give_up(Actions& out, Mission& m, std::string_view reason, const std::string& detail, double now) {
  close_award(out, m, "ended");
  close_bids(out, m, "ended");
  if (m.phase == Phase::executing) {
    out.emplace_back(SendCancel{m.spec.offer.mission, m.auction, m.executor, FailureReason::cancelled});
    release_executor(out, m);
  }
  m.phase = Phase::failed;
  m.end_reason = std::string{reason};
  BookFact f = base_fact(BookFact::Kind::failed, m, now);
  f.reason = std::string{reason};
  f.detail = detail;
  fact(out, std::move(f));
  note(out, "Mission " + m.spec.offer.mission + " failed: " + detail);
}

std::variant<Actions, std::string> MissionBook::cancel(const std::string& mission, const std::string& why, double now) {
  Actions out;
  auto it = missions_.find(mission);
  if (it == missions_.end()) return owner_ + " holds no mission '" + mission + "'";
  if (!open(it->second)) return "mission '" + mission + "' has already ended (" + std::string{to_string(it->second.phase)} + ")";
  Mission& m = it->second;
  if (m.phase == Phase::executing) {
    out.emplace_back(SendCancel{mission, m.auction, m.executor, FailureReason::cancelled});
    release_executor(out, m);
  } else if (m.phase == Phase::awarding && !m.direct && m.candidate < m.candidates.size()) {
    out.emplace_back(SendCancel{mission, m.auction, m.candidates[m.candidate].bidder, FailureReason::cancelled});
    close_award(out, m, "ended");
  }
  close_bids(out, m, "ended");
  m.phase = Phase::cancelled;
  m.end_reason = "cancelled";
  BookFact f = base_fact(BookFact::Kind::cancelled, m, now);
  f.detail = why;
  fact(out, std::move(f));
  note(out, "Mission " + mission + " cancelled (" + why + ")");
  return out;
}

// -- queries --

std::optional<MissionStatus> MissionBook::status(const std::string& mission) const {
  auto it = missions_.find(mission);
  if (it == missions_.end()) return std::nullopt;
  const Mission& m = it->second;
  return MissionStatus{m.spec, m.phase, m.auction, m.executor, m.reallocations, m.end_reason};
}

const MissionSpec* MissionBook::spec(const std::string& mission) const {
  auto it = missions_.find(mission);
  return it == missions_.end() ? nullptr : &it->second.spec;
}

std::vector<MissionStatus> MissionBook::missions() const {
  std::vector<MissionStatus> out;
  for (const auto& [id, m] : missions_) out.push_back(*status(id));
  return out;
}

std::size_t MissionBook::open_count() const {
  return static_cast<std::size_t>(
    std::count_if(missions_.begin(), missions_.end(), [this](const auto& kv) { return open(kv.second); }));
}

} // namespace hemuro::planning
