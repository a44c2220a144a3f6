#include "history/thinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hemuro::history {

namespace {

bool is_round_event(const Event& e) {
  return !e.mission.empty() && e.auction > 0 &&
         (e.kind == Kind::mission_offered || e.kind == Kind::mission_awarded || e.kind == Kind::step_opened ||
          e.kind == Kind::step_closed || e.kind == Kind::mission_unallocated);
}

bool is_milestone(const Event& e) {
  const Kind k = e.kind;
  return !e.mission.empty() && e.auction > 0 &&
         (k == Kind::mission_started || k == Kind::mission_reallocated || k == Kind::mission_completed ||
          k == Kind::mission_failed || k == Kind::mission_cancelled || k == Kind::mission_open ||
          k == Kind::execution_began || k == Kind::execution_ended);
}

// The n of a step named "<mission>#<auction>/award/<n>"; -1 for any other.
long award_attempt(const Event& e) {
  const auto at = e.name.rfind("/award/");
  if (at == std::string::npos) return -1;
  char* end = nullptr;
  const long n = std::strtol(e.name.c_str() + at + 7, &end, 10);
  return end && *end == '\0' && n >= 0 ? n : -1;
}

struct Point {
  std::uint64_t seq;
  double time;
  planning::Position p;
  double battery;
};

// How far point i is from the line between points a and b, in units of the rule's errors (> 1: keep).
double error_of(const Point& a, const Point& b, const Point& i, const ThinningRule& rule) {
  const double span = b.time - a.time;
  const double r = span > 0 ? (i.time - a.time) / span : 0.0;
  const double dx = i.p.x - (a.p.x + r * (b.p.x - a.p.x)), dy = i.p.y - (a.p.y + r * (b.p.y - a.p.y)),
               dz = i.p.z - (a.p.z + r * (b.p.z - a.p.z));
  double error = std::sqrt(dx * dx + dy * dy + dz * dz) / rule.sample_error_m;
  if (a.battery >= 0 && b.battery >= 0 && i.battery >= 0)
    error = std::max(error, std::abs(i.battery - (a.battery + r * (b.battery - a.battery))) / rule.sample_error_pct);
  return error;
}

bool out_of_range(double battery) { return battery > 100 || (battery < 0 && battery != -1.0); }  // -1: not given

// The samples of one run that the rule leaves out: not the first or the last, not out of range, and
// within the errors of the line through the kept ones (Douglas-Peucker).
void thin_run(const std::vector<Point>& run, const ThinningRule& rule, std::vector<std::uint64_t>& drop) {
  if (run.size() < 3) return;
  std::vector<bool> keep(run.size(), false);
  keep.front() = keep.back() = true;
  for (std::size_t k = 0; k < run.size(); ++k) keep[k] = keep[k] || out_of_range(run[k].battery);
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, run.size() - 1}};
  while (!spans.empty()) {
    const auto [lo, hi] = spans.back();
    spans.pop_back();
    if (hi <= lo + 1) continue;
    double worst = 0;
    std::size_t at = lo;
    for (std::size_t k = lo + 1; k < hi; ++k)
      if (const double e = error_of(run[lo], run[hi], run[k], rule); e > worst) worst = e, at = k;
    if (worst <= 1.0) continue;
    keep[at] = true;
    spans.push_back({lo, at});
    spans.push_back({at, hi});
  }
  for (std::size_t k = 0; k < run.size(); ++k)
    if (!keep[k]) drop.push_back(run[k].seq);
}

} // namespace

struct Thinner::State {
  ThinningRule rule;
  std::unordered_map<std::string, std::vector<Point>> runs;                       // by robot: its open run of samples
  std::unordered_map<std::string, std::pair<std::uint64_t, double>> last_path;    // by robot: seq, time
  struct Step {
    std::uint64_t seq = 0, close_seq = 0;
    double time = 0, bound = 0;
    bool closed = false;
    bool keep = false;     // unclosed when its round was decided, or closed late: it stays, open and close
    bool decided = false;  // its round is decided (kept or dropped) while it stays
  };
  std::unordered_map<std::string, Step> steps;  // by name, while its round may still be dropped
  struct Round {
    std::uint32_t auction = 0;
    std::vector<std::uint64_t> events;
    std::vector<std::string> steps;
  };
  struct Mission {
    std::uint32_t latest = 0;          // the latest auction seen
    std::uint32_t milestone = 0;       // the latest auction with a milestone
    std::deque<Round> pending;         // rounds past rounds_kept that a milestone may still keep
    std::uint32_t award_round = 0;     // the round whose awards are below
    std::vector<std::uint64_t> unbound_award;  // a mission_awarded before its step names its attempt
    std::map<long, std::vector<std::uint64_t>> attempts;
    std::unordered_map<long, std::string> attempt_step;
  };
  std::unordered_map<std::string, Mission> missions;

  // Drops a round's events, but the bounded waits that must stay (never closed, or late).
  void drop_events(const std::vector<std::uint64_t>& events, const std::vector<std::string>& names,
                   std::vector<std::uint64_t>& drop) {
    std::unordered_set<std::uint64_t> stay;
    for (const auto& name : names) {
      auto it = steps.find(name);
      if (it == steps.end()) continue;
      Step& st = it->second;
      if (!st.closed || st.keep) {  // its close, still to come or late, stays too
        st.keep = st.decided = true;
        stay.insert(st.seq);
        if (st.closed) stay.insert(st.close_seq);
        continue;
      }
      steps.erase(it);
    }
    for (const auto seq : events)
      if (!stay.count(seq)) drop.push_back(seq);
  }

  // Rounds that no milestone can keep any more once `auction` has begun.
  void decide(Mission& m, std::uint32_t auction, std::vector<std::uint64_t>& drop) {
    while (!m.pending.empty() && m.pending.front().auction + rule.rounds_kept <= auction) {
      drop_events(m.pending.front().events, m.pending.front().steps, drop);
      m.pending.pop_front();
    }
  }

  void milestone(Mission& m, std::uint32_t auction, std::vector<std::uint64_t>& drop) {
    if (auction > m.latest) {
      m.latest = auction;
      decide(m, auction, drop);
    }
    m.milestone = std::max(m.milestone, auction);
    // The rounds up to it stay: they are no longer pending.
    while (!m.pending.empty() && m.pending.front().auction <= auction) {
      for (const auto& name : m.pending.front().steps)
        if (auto it = steps.find(name); it != steps.end()) {
          if (it->second.closed && !it->second.keep) steps.erase(it);
          else it->second.decided = true;
        }
      m.pending.pop_front();
    }
  }

  void round_event(const Event& e, std::uint64_t seq, std::vector<std::uint64_t>& drop) {
    Mission& m = missions[e.mission];
    if (e.auction > m.latest) {
      m.latest = e.auction;
      decide(m, e.auction, drop);
    }
    if (e.kind == Kind::step_opened) steps[e.name] = {seq, 0, e.time, e.value, false, false, false};
    if (e.kind == Kind::step_closed) {
      if (auto it = steps.find(e.name); it != steps.end()) {
        Step& st = it->second;
        st.closed = true;
        st.close_seq = seq;
        if (e.time - st.time > st.bound) st.keep = true;  // late: the invariant checker must see it
        if (st.decided) {  // its round was decided while it was open: it stays, as its open did
          steps.erase(it);
          return;
        }
      }
    }
    awards(m, e, seq, drop);
    if (e.auction <= rule.rounds_kept || e.auction <= m.milestone) {  // kept
      if (e.kind == Kind::step_closed) forget_step(e.name);
      return;
    }
    auto round = std::find_if(m.pending.begin(), m.pending.end(), [&](const Round& r) { return r.auction == e.auction; });
    if (round == m.pending.end()) {
      if (e.auction < m.latest) return;  // a round decided already: what comes late stays
      m.pending.push_back({e.auction, {}, {}});
      round = std::prev(m.pending.end());
    }
    round->events.push_back(seq);
    if (e.kind == Kind::step_opened) round->steps.push_back(e.name);
  }

  void forget_step(const std::string& name) {
    if (auto it = steps.find(name); it != steps.end() && it->second.closed && !it->second.keep) steps.erase(it);
  }

  // Awards one robot after another in a round: an attempt drops once the next begins, but the first ones.
  void awards(Mission& m, const Event& e, std::uint64_t seq, std::vector<std::uint64_t>& drop) {
    if (e.auction != m.award_round) {
      m.award_round = e.auction;
      m.unbound_award.clear();
      m.attempts.clear();
      m.attempt_step.clear();
    }
    if (e.kind == Kind::mission_awarded) {
      m.unbound_award.push_back(seq);
      return;
    }
    const long n = (e.kind == Kind::step_opened || e.kind == Kind::step_closed) ? award_attempt(e) : -1;
    if (n < 0) return;
    auto& attempt = m.attempts[n];
    attempt.push_back(seq);
    if (e.kind != Kind::step_opened) return;
    attempt.insert(attempt.end(), m.unbound_award.begin(), m.unbound_award.end());
    m.unbound_award.clear();
    m.attempt_step[n] = e.name;
    const long previous = n - 1;
    if (previous < static_cast<long>(rule.awards_kept)) return;
    const auto it = m.attempts.find(previous);
    if (it == m.attempts.end()) return;
    drop_events(it->second, {m.attempt_step[previous]}, drop);
    m.attempts.erase(it);
    m.attempt_step.erase(previous);
  }

  void close_run(const std::string& robot, std::vector<std::uint64_t>& drop) {
    auto it = runs.find(robot);
    if (it == runs.end()) return;
    thin_run(it->second, rule, drop);
    it->second.clear();
  }
};

Thinner::Thinner(ThinningRule rule) : s_(std::make_unique<State>()) { s_->rule = rule; }
Thinner::~Thinner() = default;
Thinner::Thinner(Thinner&&) noexcept = default;
Thinner& Thinner::operator=(Thinner&&) noexcept = default;

void Thinner::take(const Event& e, std::uint64_t seq, std::vector<std::uint64_t>& drop) {
  State& s = *s_;
  if (!e.robot.empty()) {
    if (e.kind == Kind::robot_sample) {
      s.runs[e.robot].push_back({seq, e.time, e.position, e.battery});
    } else if (e.kind == Kind::robot_path) {
      auto [it, fresh] = s.last_path.try_emplace(e.robot, seq, e.time);
      if (!fresh) {
        if (e.time - it->second.second < s.rule.path_superseded_s) drop.push_back(it->second.first);
        it->second = {seq, e.time};
      }
    } else {
      s.close_run(e.robot, drop);
    }
  }
  if (is_round_event(e)) s.round_event(e, seq, drop);
  if (is_milestone(e)) s.milestone(s.missions[e.mission], e.auction, drop);
}

void Thinner::finish(std::vector<std::uint64_t>& drop) {
  for (auto& [robot, run] : s_->runs) s_->close_run(robot, drop);
}

History thin(const History& h, const ThinningRule& rule, ThinningCounts* counts) {
  Thinner thinner(rule);
  std::vector<std::uint64_t> drop;
  for (std::size_t i = 0; i < h.size(); ++i) thinner.take(h[i], i, drop);
  thinner.finish(drop);
  std::vector<bool> keep(h.size(), true);
  for (const auto seq : drop) keep[seq] = false;
  History out;
  out.reserve(h.size());
  ThinningCounts c;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (keep[i]) {
      out.push_back(h[i]);
      continue;
    }
    if (h[i].kind == Kind::robot_sample) ++c.samples_dropped;
    else if (h[i].kind == Kind::robot_path) ++c.paths_dropped;
    else ++c.round_events_dropped;
  }
  if (counts) *counts = c;
  return out;
}

} // namespace hemuro::history
