#include "history/invariants.hpp"

#include "planning/decomposition.hpp"
#include "planning/mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace hemuro::history {

namespace {

constexpr double never = std::numeric_limits<double>::infinity();
constexpr double epsilon = 1e-6;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

bool is_end(Kind k) { return k == Kind::mission_completed || k == Kind::mission_failed || k == Kind::mission_cancelled; }

// One robot's run of one job, from execution_began to execution_ended (or its agent going down).
struct Execution {
  std::string robot;
  std::string mission;
  std::uint32_t auction = 0;
  std::string owner;          // "" for the robot's own charging sequence
  double begin = 0.0;
  double end = never;
  bool ok = false;
  bool ended_by_down = false;
};

class Checker {
public:
  Checker(const History& h, const Bounds& b) : h_(h), b_(b) {
    end_ = h.empty() ? 0.0 : h.back().time;
    for (const auto& e : h) end_ = std::max(end_, e.time);
  }

  Verdict run() {
    index();
    mission_ends_once();
    single_executor();
    completed_by_live_robot();
    spots_released();
    steps_bounded();
    battery_in_range();
    charged_in_reach();
    grounded_at_end();
    outcomes_heard();
    failures_explained();
    terminated();
    verdict_.events = h_.size();
    verdict_.missions = submitted_.size();
    return verdict_;
  }

private:
  void fail(std::string_view invariant, double time, std::string detail) {
    verdict_.violations.push_back({std::string{invariant}, time, std::move(detail)});
  }

  // A step that started at `t` with bound `bound` may still be running when the run stopped.
  bool may_be_running(double t, double bound) const { return t + bound + b_.slack >= end_; }

  void index() {
    for (const auto& e : h_) {
      switch (e.kind) {
        case Kind::mission_submitted: submitted_.emplace(e.mission, e); break;
        case Kind::mission_open: open_.insert(e.mission); break;
        case Kind::run_ended: ended_ = &e; break;
        case Kind::execution_began: executions_.push_back({e.robot, e.mission, e.auction, e.owner, e.time}); break;
        case Kind::execution_ended:
          for (auto it = executions_.rbegin(); it != executions_.rend(); ++it)
            if (it->robot == e.robot && it->mission == e.mission && it->auction == e.auction && it->end == never) {
              it->end = e.time;
              it->ok = e.ok;
              break;
            }
          break;
        case Kind::actor_down:
          down_.push_back(e);
          for (auto& x : executions_)
            if (x.robot == e.name && x.end == never) {
              x.end = e.time;
              x.ended_by_down = true;
            }
          break;
        case Kind::actor_restarted: restarted_.push_back(e); break;
        default: break;
      }
      if (!e.mission.empty() && e.kind != Kind::execution_began && e.kind != Kind::execution_ended &&
          e.kind != Kind::execution_step && e.kind != Kind::robot_status)
        lifecycle_[e.mission].push_back(&e);
    }
  }

  void mission_ends_once() {
    std::map<std::string, std::vector<const Event*>> ends;
    for (const auto& e : h_)
      if (is_end(e.kind)) ends[e.mission].push_back(&e);
    for (const auto& [id, e] : submitted_) {
      const auto& ended = ends[id];
      if (ended.size() > 1) {
        std::string kinds;
        for (const auto* x : ended) kinds += (kinds.empty() ? "" : ", ") + std::string{to_string(x->kind)} + " at " + fmt(x->time);
        fail("mission_ends_once", ended[1]->time, id + " ended " + std::to_string(ended.size()) + " times: " + kinds);
      } else if (ended.empty() && !open_.count(id)) {
        fail("mission_ends_once", end_, id + " never ended, and no owner held it when the run stopped");
      }
    }
    for (const auto& [id, ended] : ends)
      if (!submitted_.count(id)) fail("mission_ends_once", ended.front()->time, id + " ended without being booked");
  }

  void single_executor() {
    std::map<std::pair<std::string, std::uint32_t>, int> runs;
    std::map<std::string, std::vector<const Execution*>> by_mission;
    for (const auto& x : executions_) {
      if (x.owner.empty()) continue;
      if (++runs[{x.mission, x.auction}] == 2)
        fail("single_executor", x.begin,
             x.mission + " auction " + std::to_string(x.auction) + " was executed twice (again by " + x.robot + ")");
      by_mission[x.mission].push_back(&x);
    }
    for (const auto& [id, xs] : by_mission)
      for (std::size_t i = 0; i < xs.size(); ++i)
        for (std::size_t j = i + 1; j < xs.size(); ++j) {
          const auto& a = *xs[i];
          const auto& b = *xs[j];
          if (a.robot == b.robot) continue;
          if (a.begin < b.end - epsilon && b.begin < a.end - epsilon)
            fail("single_executor", std::max(a.begin, b.begin),
                 id + " ran on " + a.robot + " (from " + fmt(a.begin) + ") and " + b.robot + " (from " + fmt(b.begin) +
                   ") at once");
        }
  }

  void completed_by_live_robot() {
    for (const auto& e : h_) {
      if (e.kind != Kind::mission_completed) continue;
      const bool ran = std::any_of(executions_.begin(), executions_.end(), [&](const Execution& x) {
        return x.robot == e.robot && x.mission == e.mission && x.auction == e.auction && x.ok && !x.ended_by_down &&
               x.end <= e.time + epsilon;
      });
      if (!ran)
        fail("completed_by_live_robot", e.time,
             e.mission + " was booked completed by " + e.robot + ", which did not run auction " +
               std::to_string(e.auction) + " to its end");
    }
  }

  bool down_at_end(const std::string& robot) const {
    double down = -1, up = -1;
    for (const auto& e : down_)
      if (e.name == robot) down = std::max(down, e.time);
    for (const auto& e : restarted_)
      if (e.name == robot) up = std::max(up, e.time);
    return down >= 0 && down >= up;
  }

  void spots_released() {
    struct Hold {
      const Event* reserved = nullptr;
      bool occupied = false;
    };
    std::map<std::string, Hold> held;  // by spot
    for (const auto& e : h_) {
      if (e.kind == Kind::spot_reserved) held[e.station] = Hold{&e, false};
      else if (e.kind == Kind::spot_occupied && held.count(e.station)) held[e.station].occupied = true;
      else if (e.kind == Kind::spot_released) held.erase(e.station);
      else if (e.kind == Kind::actor_down && e.name.find('/') == std::string::npos) {
        // A station that went down took its spots with it.
        for (auto it = held.begin(); it != held.end();)
          it = it->first.rfind(e.name + "/", 0) == 0 ? held.erase(it) : std::next(it);
      }
    }
    for (const auto& [spot, hold] : held) {
      const Event& r = *hold.reserved;
      if (r.time + b_.slack >= end_) continue;  // reserved just before the stop: the robot is on its way
      if (down_at_end(r.robot)) {
        fail("spots_released", end_, spot + " is still held for " + r.robot + ", which is down");
        continue;
      }
      const bool charging = std::any_of(executions_.begin(), executions_.end(), [&](const Execution& x) {
        return x.robot == r.robot && x.mission == r.name && x.end == never;
      });
      // A reservation whose answer was lost is released by its expiry: held for a robot that moved on,
      // it is bounded, not leaked. A spot occupied by a robot that left, or held past its expiry, is leaked.
      if (!hold.occupied && r.value + b_.slack < end_)
        fail("spots_released", end_, spot + ": the reservation for " + r.robot + " expired at " + fmt(r.value) +
                                       " and was never released");
      else if (!charging && hold.occupied)
        fail("spots_released", end_,
             spot + " is still occupied for " + r.robot + " (request " + r.name + "), which is no longer charging there");
    }
  }

  void steps_bounded() {
    // The owner's bid and award windows; a window open while its owner's process was frozen (a node
    // fault: fault_injected frozen-with-node on "<owner>/owner", value = how long) is late by that much.
    std::map<std::string, const Event*> open_steps;
    std::map<std::string, double> frozen;  // by step: simulated seconds its owner was frozen meanwhile
    for (const auto& e : h_) {
      if (e.kind == Kind::step_opened) open_steps[e.name] = &e;
      else if (e.kind == Kind::fault_injected && e.reason == "frozen-with-node" && e.name.size() > 6 &&
               e.name.compare(e.name.size() - 6, 6, "/owner") == 0) {
        const std::string owner = e.name.substr(0, e.name.size() - 6);
        for (const auto& [id, step] : open_steps)
          if (step->owner == owner) frozen[id] += e.value > 0 ? e.value : end_;
      } else if (e.kind == Kind::step_closed) {
        auto it = open_steps.find(e.name);
        if (it == open_steps.end()) continue;
        if (e.time > it->second->time + it->second->value + frozen[e.name] + b_.slack)
          fail("steps_bounded", e.time,
               "step " + e.name + " (" + it->second->reason + ") lasted " + fmt(e.time - it->second->time) +
                 " s, bound " + fmt(it->second->value) + " s");
        open_steps.erase(it);
      } else if ((e.kind == Kind::actor_down || e.kind == Kind::actor_restarted) && e.name.size() > 6 &&
                 e.name.compare(e.name.size() - 6, 6, "/owner") == 0) {
        const std::string owner = e.name.substr(0, e.name.size() - 6);
        for (auto it = open_steps.begin(); it != open_steps.end();)
          it = it->second->owner == owner ? open_steps.erase(it) : std::next(it);
      }
    }
    for (const auto& [id, e] : open_steps)
      if (!may_be_running(e->time, e->value))
        fail("steps_bounded", e->time, "step " + id + " (" + e->reason + ") was never closed");

    // An execution ends by the mission's relative deadline (the executor's own timer).
    for (const auto& x : executions_) {
      if (x.owner.empty()) continue;
      auto s = submitted_.find(x.mission);
      if (s == submitted_.end()) continue;
      const double bound = s->second.value;
      const double end = x.end == never ? end_ : x.end;
      if (end - x.begin > bound + b_.slack && !(x.end == never && may_be_running(x.begin, bound)))
        fail("steps_bounded", x.begin,
             x.robot + " ran " + x.mission + " for " + fmt(end - x.begin) + " s, past its " + fmt(bound) + " s deadline");
    }
    // A started mission hears from its executor, or is withdrawn, by deadline + grace.
    for (const auto& [id, events] : lifecycle_) {
      auto s = submitted_.find(id);
      if (s == submitted_.end()) continue;
      const double bound = s->second.value + b_.watchdog_grace;
      for (std::size_t i = 0; i < events.size(); ++i) {
        if (events[i]->kind != Kind::mission_started) continue;
        const Event* next = nullptr;
        for (std::size_t j = i + 1; j < events.size() && !next; ++j)
          if (events[j]->kind == Kind::mission_reallocated || is_end(events[j]->kind)) next = events[j];
        const double t = events[i]->time;
        if (next ? next->time > t + bound + b_.slack : !may_be_running(t, bound))
          fail("steps_bounded", t,
               id + " started on " + events[i]->robot + " at " + fmt(t) + " and was neither reported nor withdrawn within " +
                 fmt(bound) + " s");
      }
    }
    // A charging auction ends in a reservation or without one; a reservation in arrival or release.
    const double auction_bound = b_.charge_bid_window + 10 * b_.charge_award_window + 2.0;
    std::map<std::string, const Event*> requests, reservations;
    for (const auto& e : h_) {
      if (e.kind == Kind::charge_requested) requests[e.name] = &e;
      else if (e.kind == Kind::spot_reserved) {
        requests.erase(e.name);
        reservations[e.station + " " + e.name] = &e;
      } else if (e.kind == Kind::charge_ended) requests.erase(e.name);
      else if (e.kind == Kind::spot_occupied || e.kind == Kind::spot_released) reservations.erase(e.station + " " + e.name);
      else if (e.kind == Kind::actor_down) {
        // A robot's charging auction lives in its battery manager: it ends with the robot or that module.
        for (auto it = requests.begin(); it != requests.end();)
          it = it->second->robot == e.name || it->second->robot + "/battery" == e.name ? requests.erase(it)
                                                                                      : std::next(it);
        // A station that went down took its spots, and their reservations, with it.
        for (auto it = reservations.begin(); it != reservations.end();)
          it = it->second->station.rfind(e.name + "/", 0) == 0 ? reservations.erase(it) : std::next(it);
      }
    }
    for (const auto& [id, e] : requests)
      if (!may_be_running(e->time, auction_bound))
        fail("steps_bounded", e->time, "charging request " + id + " of " + e->robot + " never ended");
    for (const auto& [id, e] : reservations)
      if (e->value + b_.slack < end_)
        fail("steps_bounded", e->time, "spot reservation " + id + " at " + e->station + " outlived its expiry at " +
                                         fmt(e->value));
  }

  void battery_in_range() {
    for (const auto& e : h_)
      if (e.battery != -1.0 && !(e.battery >= 0.0 && e.battery <= 100.0 + epsilon)) {
        fail("battery_in_range", e.time, e.robot + "'s battery at " + fmt(e.battery) + " %");
        return;
      }
  }

  void charged_in_reach() {
    struct Since {
      bool out_of_reach = false;     // since its last full charge, nothing it could go to was in reach
      double drained_at = -1.0;      // [s] a drain injected into it
      double stalled_until = -1.0;   // [s] the end of a stall injected into it
      bool depleted = false;
      bool to_charge = false;        // on its way to a spot
      bool believed_in_reach = false;  // its last charge request: a spot within its estimated reach
      double battery = -1.0;         // [%] its last known level
      bool drained_empty = false;    // a drain took at least all it had
    };
    std::map<std::string, Since> robots;
    for (const auto& e : h_) {
      if (e.kind == Kind::charge_ended && e.ok) robots[e.robot] = {};
      else if (e.kind == Kind::out_of_reach) {
        robots[e.robot].out_of_reach = true;
        robots[e.robot].believed_in_reach = false;  // what it estimated at its request no longer holds
      }
      // Out of reach excuses a robot that stays where it is, or comes down: not one that sets off again.
      else if (e.kind == Kind::execution_began && e.name != planning::land_at_task && e.name != "emergencyLanding")
        robots[e.robot].out_of_reach = false;
      else if (e.kind == Kind::fault_injected && e.reason == "drain") {
        auto& r = robots[e.name];
        r.drained_at = e.time;
        r.drained_empty = r.drained_empty || (r.battery >= 0 && r.battery - e.value <= epsilon);
      }
      else if (e.kind == Kind::fault_injected && e.reason == "stall")
        robots[e.name].stalled_until = std::max(robots[e.name].stalled_until, e.time + e.value + b_.slack);
      if (e.kind == Kind::execution_began) robots[e.robot].to_charge = e.name == planning::charging_task;
      if (e.kind == Kind::charge_requested) robots[e.robot].believed_in_reach = e.value < e.battery;
      if (e.robot.empty()) continue;
      if (e.battery != -1.0) robots[e.robot].battery = e.battery;
      const bool empty = (e.battery != -1.0 && e.battery <= 0.0) ||
                         (e.kind == Kind::execution_ended && e.reason == "battery_depleted");
      if (!empty) continue;
      auto& r = robots[e.robot];
      if (r.depleted) continue;
      r.depleted = true;
      // Excused: nothing was in reach, a drain emptied it at once, or left it short on its way to a spot it
      // estimated in reach, or a stall held it where it was.
      const bool excused = r.out_of_reach || r.drained_empty ||
                           (r.drained_at >= 0 && (e.time <= r.drained_at + epsilon || (r.to_charge && r.believed_in_reach))) ||
                           e.time <= r.stalled_until;
      if (!excused)
        fail("charged_in_reach", e.time, e.robot + "'s battery reached 0 % while a charging spot was in reach");
    }
  }

  // A run stopped by its time limit (or a signal) may stop a UAV in the middle of a flight: only a run whose
  // missions all ended owes every UAV on the ground.
  void grounded_at_end() {
    if (!ended_ || ended_->reason != "all_missions_done") return;
    for (const auto& e : h_)
      if (e.kind == Kind::robot_final && e.ok)
        fail("grounded_at_end", e.time,
             e.robot + " is airborne when the run stops, at " + fmt(e.position.x) + ", " + fmt(e.position.y) + ", " +
               fmt(e.position.z) + " m");
  }

  void outcomes_heard() {
    // Every time a robot left a mission unfinished, by mission, auction and robot, in order.
    std::map<std::tuple<std::string, std::uint32_t, std::string>, std::vector<const Event*>> unfinished;
    for (const auto& e : h_)
      if ((e.kind == Kind::execution_ended && !e.ok) || e.kind == Kind::reservation_lapsed)
        unfinished[{e.mission, e.auction, e.robot}].push_back(&e);
    std::vector<const Event*> quiet;
    for (const auto& e : h_)
      if ((e.kind == Kind::fault_injected && e.reason == "mute") || e.kind == Kind::actor_restarted) quiet.push_back(&e);
    for (const auto& [id, events] : lifecycle_) {
      for (std::size_t i = 0; i < events.size(); ++i) {
        const Event& start = *events[i];
        if (start.kind != Kind::mission_started) continue;
        // The owner's next word on the mission: a reallocation, an end, or an offer under a later auction (an
        // owner restored from a journal that lost the start offers the mission again).
        const Event* next = nullptr;
        for (std::size_t j = i + 1; j < events.size() && !next; ++j)
          if (events[j]->kind == Kind::mission_reallocated || is_end(events[j]->kind) ||
              (events[j]->kind == Kind::mission_offered && events[j]->auction > start.auction))
            next = events[j];
        const Event* gave_up = nullptr;
        if (auto it = unfinished.find({id, start.auction, start.robot}); it != unfinished.end())
          for (const Event* e : it->second)
            if (e->time >= start.time && (!next || e->time <= next->time)) {
              gave_up = e;
              break;
            }
        if (!gave_up) continue;
        const double by = heard_by(gave_up->time, start.robot, start.owner, quiet);
        if (next ? next->time > by : by < end_)
          fail("outcomes_heard", gave_up->time,
               id + ": " + start.robot + " gave auction " + std::to_string(start.auction) + " up at " + fmt(gave_up->time) +
                 " (" + (gave_up->kind == Kind::reservation_lapsed ? std::string{"no start"} : gave_up->reason) +
                 "), but its owner had it running until " + (next ? fmt(next->time) : std::string{"the end"}));
      }
    }
  }

  // When the owner must have heard of a give-up at `t`: within the outcome bound, counted again from the end
  // of every fault that kept the robot quiet (mute) or the owner away (down until its restart) meanwhile.
  // `quiet`: the run's mutes and restarts.
  double heard_by(double t, const std::string& robot, const std::string& owner, const std::vector<const Event*>& quiet) const {
    double by = t + b_.outcome_bound();
    for (bool moved = true; moved;) {
      moved = false;
      for (const Event* q : quiet) {
        const Event& e = *q;
        double quiet_until = -1.0;
        if (e.kind == Kind::fault_injected && e.name == robot && e.time <= by && e.time + e.value >= t)
          quiet_until = e.time + e.value;
        if (e.kind == Kind::actor_restarted && (e.name == owner || e.name == owner + "/owner") && e.time >= t &&
            e.time <= by)
          quiet_until = e.time;
        if (quiet_until >= 0 && quiet_until + b_.outcome_bound() > by) {
          by = quiet_until + b_.outcome_bound();
          moved = true;
        }
      }
    }
    return by;
  }

  void failures_explained() {
    for (const auto& e : h_) {
      if (e.kind == Kind::mission_failed && !planning::is_mission_failure_reason(e.reason))
        fail("failures_explained", e.time, e.mission + " failed with '" + e.reason + "', which is no documented reason");
      else if (e.kind == Kind::mission_reallocated && !planning::parse_failure_reason(e.reason))
        fail("failures_explained", e.time,
             e.mission + " was reallocated for '" + e.reason + "', which is no documented reason");
    }
  }

  void terminated() {
    if (!ended_) return fail("terminated", end_, "the history has no end of run");
    if (ended_->reason != "all_missions_done")
      fail("terminated", ended_->time, "the run ended by " + ended_->reason + " with missions open");
  }

  const History& h_;
  Bounds b_;
  double end_ = 0.0;
  Verdict verdict_;
  std::map<std::string, Event> submitted_;
  std::set<std::string> open_;
  const Event* ended_ = nullptr;
  std::vector<Execution> executions_;
  std::vector<Event> down_;
  std::vector<Event> restarted_;
  std::map<std::string, std::vector<const Event*>> lifecycle_;
};

} // namespace

Verdict check(const History& history, const Bounds& bounds) { return Checker{history, bounds}.run(); }

std::vector<std::string_view> invariant_names() {
  return {"mission_ends_once", "single_executor", "completed_by_live_robot", "spots_released",
          "steps_bounded",     "battery_in_range", "charged_in_reach", "grounded_at_end", "outcomes_heard",
          "failures_explained", "terminated"};
}

} // namespace hemuro::history
