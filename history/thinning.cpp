#include "history/thinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace hemuro::history {

namespace {

bool is_round_event(const Event& e) {
  return !e.mission.empty() && e.auction > 0 &&
         (e.kind == Kind::mission_offered || e.kind == Kind::mission_awarded || e.kind == Kind::step_opened ||
          e.kind == Kind::step_closed || e.kind == Kind::mission_unallocated);
}

bool is_milestone(Kind k) {
  return k == Kind::mission_started || k == Kind::mission_reallocated || k == Kind::mission_completed ||
         k == Kind::mission_failed || k == Kind::mission_cancelled || k == Kind::mission_open ||
         k == Kind::execution_began || k == Kind::execution_ended;
}

// How far sample i is from the line between samples a and b, in units of the rule's errors (> 1: keep).
double error_of(const Event& a, const Event& b, const Event& i, const ThinningRule& rule) {
  const double span = b.time - a.time;
  const double r = span > 0 ? (i.time - a.time) / span : 0.0;
  const double x = a.position.x + r * (b.position.x - a.position.x), y = a.position.y + r * (b.position.y - a.position.y),
               z = a.position.z + r * (b.position.z - a.position.z);
  const double off = std::sqrt((i.position.x - x) * (i.position.x - x) + (i.position.y - y) * (i.position.y - y) +
                               (i.position.z - z) * (i.position.z - z));
  double error = off / rule.sample_error_m;
  if (a.battery >= 0 && b.battery >= 0 && i.battery >= 0)
    error = std::max(error, std::abs(i.battery - (a.battery + r * (b.battery - a.battery))) / rule.sample_error_pct);
  return error;
}

// Marks which of one run of a robot's samples (indices into `h`) to keep.
void keep_samples(const History& h, const std::vector<std::size_t>& run, const ThinningRule& rule, std::vector<bool>& keep) {
  if (run.empty()) return;
  keep[run.front()] = keep[run.back()] = true;
  for (std::size_t k : run)  // -1: no level given
    if (h[k].battery > 100 || (h[k].battery < 0 && h[k].battery != -1.0)) keep[k] = true;
  std::vector<std::pair<std::size_t, std::size_t>> spans{{0, run.size() - 1}};
  while (!spans.empty()) {
    const auto [lo, hi] = spans.back();
    spans.pop_back();
    if (hi <= lo + 1) continue;
    double worst = 0;
    std::size_t at = lo;
    for (std::size_t k = lo + 1; k < hi; ++k) {
      const double e = error_of(h[run[lo]], h[run[hi]], h[run[k]], rule);
      if (e > worst) worst = e, at = k;
    }
    if (worst <= 1.0) continue;
    keep[run[at]] = true;
    spans.push_back({lo, at});
    spans.push_back({at, hi});
  }
}

// The n of a step named "<mission>#<auction>/award/<n>"; -1 for any other.
long award_attempt(const Event& e) {
  const auto at = e.name.rfind("/award/");
  if (at == std::string::npos) return -1;
  char* end = nullptr;
  const long n = std::strtol(e.name.c_str() + at + 7, &end, 10);
  return end && *end == '\0' && n >= 0 ? n : -1;
}

} // namespace

History thin(const History& h, const ThinningRule& rule, ThinningCounts* counts) {
  std::vector<bool> keep(h.size(), true);
  ThinningCounts c;

  // Samples: runs of a robot's samples between its other events.
  std::unordered_map<std::string, std::vector<std::size_t>> runs;
  auto close_run = [&](const std::string& robot) {
    auto it = runs.find(robot);
    if (it == runs.end() || it->second.empty()) return;
    for (std::size_t k : it->second) keep[k] = false;
    keep_samples(h, it->second, rule, keep);
    it->second.clear();
  };
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Event& e = h[i];
    if (e.robot.empty() || e.kind == Kind::robot_path) continue;
    if (e.kind == Kind::robot_sample) runs[e.robot].push_back(i);
    else close_run(e.robot);
  }
  for (auto& [robot, run] : runs) close_run(robot);

  // Paths replaced at once.
  std::unordered_map<std::string, std::size_t> last_path;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Event& e = h[i];
    if (e.kind != Kind::robot_path) continue;
    if (auto it = last_path.find(e.robot); it != last_path.end() && e.time - h[it->second].time < rule.path_superseded_s) {
      keep[it->second] = false;
      ++c.paths_dropped;
    }
    last_path[e.robot] = i;
  }

  // Auction rounds: the first ones and those up to each milestone.
  std::unordered_map<std::string, std::uint32_t> last_auction;
  for (const Event& e : h)
    if (!e.mission.empty()) last_auction[e.mission] = std::max(last_auction[e.mission], e.auction);
  std::unordered_map<std::string, std::set<std::uint32_t>> milestones;
  for (const Event& e : h)
    if (!e.mission.empty() && e.auction > 0 && is_milestone(e.kind)) milestones[e.mission].insert(e.auction);
  for (const auto& [mission, a] : last_auction) milestones[mission].insert(a);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Event& e = h[i];
    if (!is_round_event(e) || e.auction <= rule.rounds_kept) continue;
    const auto& m = milestones[e.mission];
    const auto next = m.lower_bound(e.auction);  // the first milestone at or after this round
    if (next != m.end() && *next - e.auction < rule.rounds_kept) continue;
    keep[i] = false;
    ++c.round_events_dropped;
  }

  // Awards one after another within a round: the first ones and the last.
  struct Round {
    std::unordered_map<std::string, long> attempt_of;  // robot -> n
    long last = -1;
  };
  std::map<std::pair<std::string, std::uint32_t>, Round> rounds;
  for (const Event& e : h)
    if (e.kind == Kind::step_opened && !e.mission.empty())
      if (const long n = award_attempt(e); n >= 0) {
        Round& r = rounds[{e.mission, e.auction}];
        r.attempt_of[e.robot] = n;
        r.last = std::max(r.last, n);
      }
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Event& e = h[i];
    if (!keep[i] || e.mission.empty()) continue;
    long n = -1;
    if (e.kind == Kind::step_opened || e.kind == Kind::step_closed) n = award_attempt(e);
    const auto r = rounds.find({e.mission, e.auction});
    if (r == rounds.end()) continue;
    if (e.kind == Kind::mission_awarded)
      if (const auto a = r->second.attempt_of.find(e.robot); a != r->second.attempt_of.end()) n = a->second;
    if (n < static_cast<long>(rule.awards_kept) || n == r->second.last) continue;
    keep[i] = false;
    ++c.round_events_dropped;
  }

  History out;
  out.reserve(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (keep[i]) out.push_back(h[i]);
    else if (h[i].kind == Kind::robot_sample) ++c.samples_dropped;
  }
  if (counts) *counts = c;
  return out;
}

} // namespace hemuro::history
