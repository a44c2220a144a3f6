#include "planning/robot_book.hpp"

#include "planning/estimate.hpp"
#include "planning/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hemuro::planning {

using robot::Abort;
using robot::AnswerTask;
using robot::AskBidder;
using robot::Began;
using robot::CancelCharge;
using robot::ChargingDone;
using robot::Docked;
using robot::Ended;
using robot::Execute;
using robot::FindOwner;
using robot::Journal;
using robot::MissionEnergy;
using robot::OutOfReach;
using robot::Publish;
using robot::SendConfirm;
using robot::SendDone;
using robot::SendFailure;
using robot::SendProposal;
using robot::SendRefusal;
using robot::SendState;
using robot::StatusChanged;
using RobotTimerKind = robot::TimerKind;
using RobotNote = robot::Note;
using RobotTimer = robot::Timer;

namespace {
std::string fmt(double v) { return number_text(v); }
} // namespace

RobotBook::RobotBook(RobotSelf self, RobotBookSettings settings, RobotView initial)
  : self_(std::move(self)), settings_(std::move(settings)), view_(std::move(initial)) {}

// -- the blackboard --

RobotView RobotBook::view(double now) const {
  RobotView v = view_;
  v.time = now;
  v.accepting = can_take_work();
  v.free_at = now + schedule_end(now).wait;
  return v;
}

void RobotBook::note(Out& out, std::string text) const { out.push_back(RobotNote{std::move(text)}); }

void RobotBook::publish(Out& out, double now) const { out.push_back(Publish{view(now)}); }

void RobotBook::set_status(Out& out, RobotStatus s, double now) {
  if (view_.status == RobotStatus::failure) return;
  const bool changed = view_.status != s;
  view_.status = s;
  view_.mission = running_ ? running_->offer.mission : reserved_ ? reserved_->offer.mission : std::string{};
  publish(out, now);
  if (changed) out.push_back(StatusChanged{s, view_.mission});
}

void RobotBook::journal(Out& out, const WorkRecord& r) const { out.push_back(Journal{r}); }

bool RobotBook::has_owner(const Job& job) const {
  return job.kind != JobKind::charging && job.kind != JobKind::landing && !job.owner.empty();
}

bool RobotBook::holds_mission(const std::optional<Job>& job) {
  return job && (job->kind == JobKind::auctioned || job->kind == JobKind::direct);
}

std::size_t RobotBook::held() const {
  return (reserved_ ? 1 : 0) + (holds_mission(running_) ? 1 : 0) + queue_.size();
}

bool RobotBook::can_take_work() const {
  if (saving_for_scarce_ && !view_.charge_pending) return false;
  if (settings_.sabotage_stays_airborne && view_.airborne) return false;  // the broken variant only hovers
  if (settings_.queue <= 1)
    return view_.status == RobotStatus::available && !view_.charge_pending && !reserved_ && !running_ && !next_;
  if (view_.status == RobotStatus::failure || view_.status == RobotStatus::charging) return false;
  if (view_.charge_pending || next_ || reserved_) return false;
  if (running_ && running_->kind != JobKind::auctioned && running_->kind != JobKind::direct) return false;
  return held() < static_cast<std::size_t>(settings_.queue);
}

bool RobotBook::holds(const std::string& mission, std::uint32_t auction) const {
  auto is = [&](const std::optional<Job>& j) { return j && j->offer.mission == mission && j->auction == auction; };
  if (is(reserved_) || is(running_)) return true;
  return std::any_of(queue_.begin(), queue_.end(),
                     [&](const Queued& q) { return q.job.offer.mission == mission && q.job.auction == auction; });
}

bool RobotBook::owes(const std::string& mission, std::uint32_t auction) const {
  return unacked_.count({mission, auction}) > 0;
}

// Where, when and with what battery the robot will be free, by its estimates.
ScheduleEnd RobotBook::schedule_end(double now) const {
  RunningWork work;
  if (holds_mission(running_)) {
    work.busy = true;
    work.until = running_since_ + running_plan_.duration;
    work.energy_left = running_energy_left_;
    work.end = running_plan_.end;
  }
  std::deque<QueuedMission> queued;
  for (const auto& q : queue_)
    queued.push_back({q.job.offer.mission, q.job.auction, q.plan.duration, q.plan.energy, q.plan.end, q.begin_by});
  if (reserved_)
    queued.push_back({reserved_->offer.mission, reserved_->auction, reserved_plan_.duration, reserved_plan_.energy,
                      reserved_plan_.end, 0.0});
  return planning::schedule_end(view_.position, view_.battery, now, work, queued);
}

// The view the estimates start from: the end of the robot's schedule.
RobotView RobotBook::start_view(const ScheduleEnd& end) const {
  RobotView s = view_;
  if (held() > 0) {
    s.position = end.position;
    s.airborne = false;
    s.battery = end.battery;
  }
  return s;
}

// -- pricing --

// Why this robot can never do `offer` (its filters exclude the robot, or its model lacks the task), or nothing.
std::optional<std::string> RobotBook::incapable_of(const MissionOffer& offer) const {
  const RobotModel& model = *self_.model;
  if (auto why = filter_refusal(model, {offer.categories, offer.models})) return why;
  if (!model.can_do(offer.task)) return "model '" + model.name + "' cannot do task '" + offer.task + "'";
  return std::nullopt;
}

// Prices `offer` from the end of the schedule with the robot's path oracle; nothing when a leg
// needs the world (then the bidder asks it).
std::optional<RobotBook::Quote> RobotBook::quote(const MissionOffer& offer, double now) const {
  const RobotModel& model = *self_.model;
  const auto end = schedule_end(now);
  const auto from = start_view(end);
  Quote q;
  q.wait = held() > 0 ? end.wait : 0.0;
  if (auto why = incapable_of(offer)) {
    q.refusal = *why;
    q.kind = RefusalKind::incapable;
    return q;
  }
  auto decomposed = decompose(model, {offer.task, offer.goals}, self_.base, from.airborne);
  if (auto* err = std::get_if<DecompositionError>(&decomposed)) {
    q.refusal = err->reason;
    return q;
  }
  const auto& plan = std::get<Plan>(decomposed);
  const StartState start{from.position, from.airborne, false, from.battery};
  const auto legs = motion_legs(plan, start);
  if (!self_.oracle) return std::nullopt;
  auto lengths = oracle_lengths(*self_.oracle, legs);
  if (!lengths) return std::nullopt;
  const auto est = estimate(model, plan, start, *lengths);
  return decide(est, end, offer.deadline, legs.empty() ? start.position : legs.back().to);
}

RobotBook::Quote RobotBook::decide(const Estimate& est, const ScheduleEnd& end, double deadline,
                                   const Position& finish) const {
  Quote q;
  q.wait = held() > 0 ? end.wait : 0.0;
  const auto d = decide_queued_bid(est, {end.position, held() > 0 ? end.battery : view_.battery, q.wait}, deadline,
                                   settings_.bid, held() > 0);
  q.propose = d.propose;
  q.refusal = d.refusal;
  q.kind = d.kind;
  q.price = d.price;
  q.short_of_battery = d.short_of_battery;
  q.energy = est.energy;
  q.duration = est.duration;
  q.plan = {est.duration, est.energy, finish};
  return q;
}

// Prices `what`'s offer and carries on with priced(): at once from the oracle, or when the bidder answers.
void RobotBook::price(Out& out, PriceFor what, double bound, double now) {
  if (auto q = quote(what.call.offer, now)) return priced(out, what, *q, now);
  what.end = schedule_end(now);
  const std::uint64_t token = ++tokens_;
  out.push_back(AskBidder{token, what.call.offer, start_view(what.end), bound});
  pricing_.emplace(token, std::move(what));
}

robot::Actions RobotBook::on_bidder(std::uint64_t token, const BidderAnswer& a, double now) {
  Out out;
  auto it = pricing_.find(token);
  if (it == pricing_.end()) return out;
  const PriceFor what = std::move(it->second);
  pricing_.erase(it);
  Quote q;
  q.wait = held() > 0 ? what.end.wait : 0.0;
  if (!a.answered) {
    q.refusal = "bidder unavailable: " + a.refusal;
  } else if (!a.propose) {
    q.refusal = a.refusal;
    q.kind = a.kind;
    q.short_of_battery = a.short_of_battery;
  } else {
    Estimate e;
    e.energy = a.energy;
    e.duration = a.duration;
    q = decide(e, what.end, what.call.offer.deadline, what.end.position);
    q.plan.end = a.end;
  }
  priced(out, what, q, now);
  return out;
}

void RobotBook::priced(Out& out, const PriceFor& what, const Quote& q, double now) {
  const Call& c = what.call;
  switch (what.purpose) {
    case PriceFor::Purpose::call:
      if (!q.propose) {
        note_shortage(out, q, c.scarce, c.offer.mission, now);
        return refuse(out, c.owner, c.offer.mission, c.auction, q.kind, q.refusal, what.latency);
      }
      bid_at_ = now;
      out.push_back(RobotNote{"Bidding " + fmt(q.price) + " for " + c.offer.mission + " (" + fmt(q.energy) + " %, " +
                           fmt(q.duration) + " s" + (q.wait > 0 ? ", after " + fmt(q.wait) + " s" : std::string{}) + ")",
                         true});
      out.push_back(SendProposal{c.owner, c.offer.mission, c.auction, q.price, q.energy, q.duration, q.wait, what.latency});
      return;
    case PriceFor::Purpose::award:
      if (!can_take_work()) return refuse(out, c.owner, c.offer.mission, c.auction, RefusalKind::busy, busy_reason());
      if (!q.propose) return refuse(out, c.owner, c.offer.mission, c.auction, q.kind, q.refusal);
      reserved_ = Job{JobKind::auctioned, c.offer, c.auction, c.owner, {}, false, false};
      reserved_plan_ = q.plan;
      if (!running_) set_status(out, RobotStatus::reserved, now);
      else publish(out, now);
      note(out, "I won " + c.offer.mission + "; confirming");
      out.push_back(RobotTimer{RobotTimerKind::unlock, now + 2.0 * settings_.award_window, c.offer.mission, c.auction});
      out.push_back(SendConfirm{c.owner, c.offer.mission, c.auction, q.energy, q.duration, q.wait});
      return;
    case PriceFor::Purpose::task: {
      if (!can_take_work() || !q.propose) {
        out.push_back(AnswerTask{what.token, c.offer.mission, false, q.propose ? busy_reason() : q.refusal});
        return;
      }
      out.push_back(AnswerTask{what.token, c.offer.mission, true, {}});
      Job job{JobKind::direct, c.offer, c.auction, c.owner, {}, false, false};
      if (running_ || next_ || !queue_.empty()) {
        journal(out, {WorkRecord::Kind::running, c.offer.mission, c.auction, c.owner});
        queue_.push_back(Queued{std::move(job), q.plan, now + 2.0 * q.wait + 30.0});
        return publish(out, now);
      }
      return run(out, std::move(job), q.plan, false, now);
    }
  }
}

std::string RobotBook::busy_reason() const {
  if (view_.charge_pending) return "busy: charging requested";
  return "busy: " + std::string{to_string(view_.status)} + (view_.mission.empty() ? "" : " " + view_.mission);
}

void RobotBook::refuse(Out& out, const std::string& owner, const std::string& mission, std::uint32_t auction,
                       RefusalKind kind, std::string why, double delay) const {
  out.push_back(SendRefusal{owner, mission, auction, kind, std::move(why), delay});
}

// -- Contract-Net --

robot::Actions RobotBook::on_call(const Call& c, double latency, double now) {
  Out out;
  if (auto why = incapable_of(c.offer)) {
    refuse(out, c.owner, c.offer.mission, c.auction, RefusalKind::incapable, *why, latency);
    return out;
  }
  if (!can_take_work()) {
    refuse(out, c.owner, c.offer.mission, c.auction, RefusalKind::busy, busy_reason(), latency);
    return out;
  }
  PriceFor what;
  what.purpose = PriceFor::Purpose::call;
  what.call = c;
  what.latency = latency;
  price(out, std::move(what), 0.5 * c.bid_window, now);
  return out;
}

// Calibrated estimates: an idle robot that declines work for its battery, and bids for nothing
// else within the shortage wait, asks its battery to charge now, between missions. Short for a scarce
// mission, it asks at once and takes no other work until the charge is under way: few robots can
// do that one.
void RobotBook::note_shortage(Out& out, const Quote& q, bool scarce, const std::string& mission, double now) {
  if (q.short_of_battery <= 0.0 || !settings_.bid.finish_above_low || held() > 0) return;
  if (scarce && !saving_for_scarce_) {
    saving_for_scarce_ = true;
    note(out, "Short of battery for " + mission + ", which few robots can do: charging before other work");
    out.push_back(MissionEnergy{0.0, q.short_of_battery});
  }
  shortage_ = shortage_ > 0.0 ? std::min(shortage_, q.short_of_battery) : q.short_of_battery;
  short_at_ = now;
  if (shortage_pending_) return;
  shortage_pending_ = true;
  out.push_back(RobotTimer{RobotTimerKind::shortage, now + settings_.shortage_wait, {}, 0});
}

void RobotBook::on_shortage(Out& out, double) {
  shortage_pending_ = false;
  saving_for_scarce_ = false;
  const double wanted = shortage_;
  shortage_ = 0.0;
  if (bid_at_ >= short_at_ || held() > 0 || !can_take_work()) return;
  out.push_back(MissionEnergy{0.0, wanted});
}

robot::Actions RobotBook::on_award(const MissionOffer& offer, std::uint32_t auction, const std::string& owner,
                                   double now) {
  Out out;
  if (reserved_ && reserved_->offer.mission == offer.mission && reserved_->auction == auction) {
    // The award came twice: confirm again, nothing changes.
    out.push_back(SendConfirm{owner, offer.mission, auction, 0.0, 0.0, 0.0});
    return out;
  }
  if (holds(offer.mission, auction) || owes(offer.mission, auction)) return out;  // started already: a repeat
  if (!can_take_work()) {
    refuse(out, owner, offer.mission, auction, RefusalKind::busy, busy_reason());
    return out;
  }
  PriceFor what;
  what.purpose = PriceFor::Purpose::award;
  what.call = Call{offer, auction, owner, 0.0, false};
  price(out, std::move(what), 0.5 * settings_.award_window, now);
  return out;
}

robot::Actions RobotBook::on_start(const std::string& mission, std::uint32_t auction, double begin_by, double now) {
  Out out;
  if (holds(mission, auction) && !(reserved_ && reserved_->offer.mission == mission && reserved_->auction == auction))
    return out;  // repeated: it runs, or waits in the queue
  if (unacked_.count({mission, auction})) return out;  // already done: the outcome is on its way
  if (!reserved_ || reserved_->offer.mission != mission || reserved_->auction != auction) {
    out.push_back(SendFailure{{}, mission, auction, FailureReason::cancelled,
                              "not reserved for it (the reservation lapsed or was dropped)"});
    return out;
  }
  Job job = std::move(*reserved_);
  reserved_.reset();
  if (running_ || next_ || !queue_.empty()) {
    // Behind what it holds: it begins by begin_by or reports a timeout (see run_next).
    if (has_owner(job) && !job.repeat) journal(out, {WorkRecord::Kind::running, job.offer.mission, job.auction, job.owner});
    queue_.push_back(Queued{std::move(job), reserved_plan_, begin_by});
    publish(out, now);
    return out;
  }
  run(out, std::move(job), reserved_plan_, false, now);
  return out;
}

void RobotBook::unlock(Out& out, const std::string& mission, std::uint32_t auction, double now) {
  if (!reserved_ || reserved_->offer.mission != mission || reserved_->auction != auction) return;
  note(out, "No start for " + mission + " in time; available again");
  // The owner hears it (it may have sent a start that was lost): it offers the mission again at once.
  const Job lapsed = std::move(*reserved_);
  reserved_.reset();
  out.push_back(robot::Lapsed{lapsed.offer.mission, lapsed.auction, lapsed.owner});
  if (!settings_.sabotage_gives_up_silently)
    report(out, lapsed, false, FailureReason::no_start,
           "no start within " + number_text(2.0 * settings_.award_window, "%g") + " s of the confirmation", 0.0, now);
  if (!running_) set_status(out, RobotStatus::available, now);
  else publish(out, now);
}

robot::Actions RobotBook::on_cancel(const std::string& mission, std::uint32_t auction, FailureReason reason,
                                    double now) {
  Out out;
  if (reserved_ && reserved_->offer.mission == mission && reserved_->auction == auction) {
    reserved_.reset();
    if (!running_) set_status(out, RobotStatus::available, now);
    else publish(out, now);
    return out;
  }
  for (auto it = queue_.begin(); it != queue_.end(); ++it)
    if (it->job.offer.mission == mission && it->job.auction == auction) {
      journal(out, {WorkRecord::Kind::ended, mission, auction, it->job.owner, false, reason,
                    "cancelled by its owner before it began", 0.0});
      queue_.erase(it);
      publish(out, now);
      return out;
    }
  if (running_ && running_->offer.mission == mission && running_->auction == auction) {
    running_->cancelled_by_owner = true;
    out.push_back(Abort{mission, reason, "cancelled by its owner"});
  }
  return out;
}

robot::Actions RobotBook::on_ack(const std::string& mission, std::uint32_t auction) {
  Out out;
  auto it = unacked_.find({mission, auction});
  if (it == unacked_.end()) return out;
  WorkRecord r = it->second.record;
  r.kind = WorkRecord::Kind::acknowledged;
  journal(out, r);
  acknowledged_[it->first] = r;
  unacked_.erase(it);
  return out;
}

robot::Actions RobotBook::on_query(const std::string& mission, std::uint32_t auction, const std::string& owner) {
  SendState answer{owner, mission, auction, ExecutorState::unknown, FailureReason::failure, 0.0};
  auto done = unacked_.find({mission, auction});
  const bool queued = std::any_of(queue_.begin(), queue_.end(), [&](const Queued& x) {
    return x.job.offer.mission == mission && x.job.auction == auction;
  });
  if ((running_ && running_->offer.mission == mission && running_->auction == auction) || queued)
    answer.state = ExecutorState::running;
  else if (reserved_ && reserved_->offer.mission == mission && reserved_->auction == auction)
    answer.state = ExecutorState::reserved;
  else if (done != unacked_.end() || acknowledged_.count({mission, auction})) {
    const auto& r = done != unacked_.end() ? done->second.record : acknowledged_.at({mission, auction});
    answer.state = r.ok ? ExecutorState::succeeded : ExecutorState::failed;
    answer.reason = r.reason;
    answer.execution_time = r.execution_time;
  }
  return {answer};
}

// -- task module --

robot::Actions RobotBook::on_add_task(std::uint64_t token, const MissionOffer& offer, std::uint32_t auction,
                                      const std::string& owner, double now) {
  Out out;
  if (!can_take_work()) {
    out.push_back(AnswerTask{token, offer.mission, false, busy_reason()});
    return out;
  }
  PriceFor what;
  what.purpose = PriceFor::Purpose::task;
  what.call = Call{offer, auction, owner, 0.0, false};
  what.token = token;
  price(out, std::move(what), 0.5 * settings_.award_window, now);
  return out;
}

robot::Actions RobotBook::on_emergency(const MissionOffer& offer, std::uint32_t auction, const std::string& owner,
                                       double now) {
  Out out;
  note(out, "Emergency " + offer.mission + " (" + offer.task + ") from " + owner);
  queue_first(out, Job{JobKind::emergency, offer, auction, owner, {}, false, false}, FailureReason::preempted,
              "pre-empted by emergency " + offer.mission, now);
  return out;
}

// Runs `job` now, or as soon as the running job has stopped (which it is asked to).
void RobotBook::queue_first(Out& out, Job job, FailureReason reason, const std::string& why, double now) {
  if (reserved_) {
    note(out, "Dropping my reservation of " + reserved_->offer.mission);
    reserved_.reset();
  }
  if (running_) {
    if (next_ && next_->kind != JobKind::charging && !next_->owner.empty()) report(out, *next_, false, reason, why, 0.0, now);
    next_ = std::move(job);
    out.push_back(Abort{running_->offer.mission, reason, why});
    return;
  }
  run(out, std::move(job), Planned{}, false, now);
}

void RobotBook::run(Out& out, Job job, Planned plan, bool journaled, double now) {
  running_ = std::move(job);
  running_plan_ = plan;
  running_since_ = now;
  running_energy_left_ = plan.energy;
  const bool charging = running_->kind == JobKind::charging;
  set_status(out, charging ? RobotStatus::charging : RobotStatus::executing, now);
  if (has_owner(*running_) && !running_->repeat && !journaled)
    journal(out, {WorkRecord::Kind::running, running_->offer.mission, running_->auction, running_->owner});
  out.push_back(Began{running_->offer.mission, running_->auction, has_owner(*running_) ? running_->owner : std::string{},
                      running_->offer.task});
  out.push_back(Execute{running_->offer, running_->auction, charging, running_->ticket, view_});
}

// -- outcomes: kept until the owner acknowledges them --

void RobotBook::keep_outcome(const WorkRecord& r) { unacked_[{r.mission, r.auction}] = Outcome{r, 0}; }

void RobotBook::report(Out& out, const Job& job, bool ok, FailureReason reason, const std::string& detail, double took,
                       double now) {
  WorkRecord r{WorkRecord::Kind::ended, job.offer.mission, job.auction, job.owner, ok, reason, detail, took};
  if (!job.repeat) journal(out, r);
  keep_outcome(r);
  send_outcome(out, {r.mission, r.auction}, now);
}

void RobotBook::send_outcome(Out& out, const Key& key, double now) {
  auto it = unacked_.find(key);
  if (it == unacked_.end()) return;
  const auto& r = it->second.record;
  if (r.ok) out.push_back(SendDone{r.owner, r.mission, r.auction, r.execution_time});
  else out.push_back(SendFailure{r.owner, r.mission, r.auction, r.reason, r.detail});
  out.push_back(RobotTimer{RobotTimerKind::report, now + settings_.report_period, r.mission, r.auction});
}

robot::Actions RobotBook::report_outcome(const std::string& mission, std::uint32_t auction, double now) {
  Out out;
  send_outcome(out, {mission, auction}, now);
  return out;
}

// Every other repetition asks the directory where the owner is now (it may have restarted).
void RobotBook::report_again(Out& out, const std::string& mission, std::uint32_t auction, double now) {
  auto it = unacked_.find({mission, auction});
  if (it == unacked_.end()) return;
  if (++it->second.reports > settings_.max_reports) {
    note(out, "No owner acknowledged " + mission + " after " + std::to_string(settings_.max_reports) +
                " reports; giving up");
    unacked_.erase(it);
    return;
  }
  if (it->second.reports % 2 == 0) {
    out.push_back(FindOwner{it->second.record.owner, mission, auction});
    return;
  }
  send_outcome(out, {mission, auction}, now);
}

// -- module reports --

robot::Actions RobotBook::on_progress(const std::string& mission, double remaining_energy, bool docking, double) {
  Out out;
  if (!running_ || running_->offer.mission != mission) return out;
  if (running_->kind == JobKind::charging) {
    if (docking) out.push_back(Docked{running_->ticket.request});
    return out;
  }
  running_energy_left_ = remaining_energy;
  out.push_back(MissionEnergy{remaining_energy, 0.0});
  return out;
}

robot::Actions RobotBook::on_ended(const std::string& mission, bool ok, FailureReason reason, const std::string& detail,
                                   double took, double now, std::optional<bool> airborne) {
  Out out;
  if (!running_ || running_->offer.mission != mission) return out;
  if (airborne) view_.airborne = *airborne;
  Job job = std::move(*running_);
  running_.reset();
  out.push_back(Ended{job.offer.mission, job.auction, has_owner(job) ? job.owner : std::string{}, ok, reason, detail, took});
  if (job.kind == JobKind::charging) {
    if (!ok) out.push_back(CancelCharge{job.ticket.request, detail});
  } else if (job.kind == JobKind::landing) {
    if (!ok && view_.airborne && !landing_retry_armed_) {
      landing_retry_armed_ = true;
      out.push_back(RobotTimer{RobotTimerKind::landing, now + settings_.landing_retry, {}, 0});
    }
  } else {
    out.push_back(MissionEnergy{0.0, 0.0});
    if (has_owner(job) && !job.cancelled_by_owner) report(out, job, ok, reason, detail, took, now);
    if (ok && !job.repeat && settings_.sabotage_completes_twice && !next_) {
      Job again = job;
      again.repeat = true;
      next_ = std::move(again);
    }
  }
  set_status(out, RobotStatus::available, now);
  run_next(out, now);
  return out;
}

// After a job: an emergency or the charging sequence first, then the queue in order; a queued
// mission that can no longer begin by its bound is reported as a timeout, never run late.
void RobotBook::run_next(Out& out, double now) {
  if (next_) {
    Job n = std::move(*next_);
    next_.reset();
    return run(out, std::move(n), Planned{}, false, now);
  }
  while (!queue_.empty()) {
    Queued q = std::move(queue_.front());
    queue_.pop_front();
    if (now > q.begin_by + 1e-9) {
      report(out, q.job, false, FailureReason::timeout, "could not begin it by " + fmt(q.begin_by) + " s", 0.0, now);
      continue;
    }
    return run(out, std::move(q.job), q.plan, true, now);
  }
  if (reserved_) set_status(out, RobotStatus::reserved, now);
  if (idle_in_the_air() && !landing_retry_armed_) come_down(out, now);
}

// -- coming down --

bool RobotBook::idle_in_the_air() const {
  return view_.airborne && !running_ && !next_ && !settings_.sabotage_stays_airborne;
}

// The energy [battery %] to fly `offer`'s plan from where the robot is, up to its charging step (straight lines
// where the oracle cannot tell: flights are straight).
double RobotBook::landing_energy(const MissionOffer& offer) const {
  const RobotModel& model = *self_.model;
  auto decomposed = decompose(model, {offer.task, offer.goals}, self_.base, view_.airborne);
  if (!std::holds_alternative<Plan>(decomposed)) return std::numeric_limits<double>::infinity();
  auto& plan = std::get<Plan>(decomposed);
  start_at_the_spot(model, plan, view_.position, view_.airborne);
  const StartState start{view_.position, view_.airborne, view_.airborne, view_.battery};
  const auto legs = motion_legs(plan, start);
  auto lengths = self_.oracle ? oracle_lengths(*self_.oracle, legs) : std::nullopt;
  const auto est = estimate(model, plan, start, lengths ? *lengths : straight_line_lengths(legs));
  if (!est.feasible) return std::numeric_limits<double>::infinity();
  std::size_t charge = 0;
  while (charge < plan.steps.size() && plan.steps[charge].spec.action != ActionKind::charge) ++charge;
  return est.energy_between(0, charge);
}

double RobotBook::nearest_landing_energy() const {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& place : self_.landing_places)
    least = std::min(least, landing_energy({{}, land_at_task, {place}, 0.0, {}, {}}));
  return least;
}

std::optional<Goal> RobotBook::nearest_landing_in_reach() const {
  std::vector<Goal> places = self_.landing_places;
  auto distance = [&](const Goal& g) {
    return std::hypot(g.position.x - view_.position.x, g.position.y - view_.position.y);
  };
  std::stable_sort(places.begin(), places.end(), [&](const Goal& a, const Goal& b) { return distance(a) < distance(b); });
  for (const auto& place : places)
    if (landing_energy({{}, land_at_task, {place}, 0.0, {}, {}}) <= view_.battery - settings_.landing_reserve)
      return place;
  return std::nullopt;
}

// Lands at the nearest safe place in reach, or at once where it is.
void RobotBook::come_down(Out& out, double now) {
  const RobotModel& model = *self_.model;
  auto place = nearest_landing_in_reach();
  MissionOffer landing;
  if (place) {
    landing = {self_.name + ":landing", land_at_task, {*place}, 600.0, {}, {}};
    note(out, "Airborne with nothing to fly: landing at " + (place->name.empty() ? std::string{"a safe place"} : place->name));
  } else {
    landing = model.can_do("emergencyLanding")
                ? MissionOffer{self_.name + ":emergencyLanding", "emergencyLanding", {}, 600.0, {}, {}}
                : MissionOffer{self_.name + ":emergencyLanding", land_at_task, {{"here", view_.position}}, 600.0, {}, {}};
    note(out, "Airborne with no landing place in reach (battery " + fmt(view_.battery) + " %): landing here");
    out.push_back(OutOfReach{view_.battery, nearest_landing_energy(), "no landing place in reach: an emergency landing"});
  }
  run(out, Job{JobKind::landing, std::move(landing), 0, {}, {}, false, false}, Planned{}, false, now);
}

// Gives back every mission queued behind the running one (its owners offer them again).
void RobotBook::return_queue(Out& out, FailureReason reason, const std::string& why, double now) {
  while (!queue_.empty()) {
    Queued q = std::move(queue_.front());
    queue_.pop_front();
    report(out, q.job, false, reason, why, 0.0, now);
  }
}

robot::Actions RobotBook::on_battery(double level, bool charge_pending, double now) {
  Out out;
  const bool changed = level != view_.battery || charge_pending != view_.charge_pending;
  const bool charging_requested = charge_pending && !view_.charge_pending;
  view_.battery = level;
  view_.charge_pending = charge_pending;
  if (level <= 0.0 && view_.status != RobotStatus::failure) {
    deplete(out, now);
    return out;
  }
  if (charging_requested) redirect_for_charging(out, now);
  if (changed) publish(out, now);
  return out;
}

// A robot that goes low in the middle of a mission gives it back at once
// (its owner re-auctions it) instead of finishing it on a failing battery.
void RobotBook::redirect_for_charging(Out& out, double now) {
  if (reserved_) {
    note(out, "Dropping my reservation of " + reserved_->offer.mission + ": going to charge");
    reserved_.reset();
    if (!running_) set_status(out, RobotStatus::available, now);
  }
  return_queue(out, FailureReason::low_battery, "battery " + fmt(view_.battery) + " %: going to charge first", now);
  if (!running_ || (running_->kind != JobKind::auctioned && running_->kind != JobKind::direct)) return;
  note(out, "Redirecting " + running_->offer.mission + ": battery " + fmt(view_.battery) + " %, going to charge");
  out.push_back(Abort{running_->offer.mission, FailureReason::low_battery,
                      "battery " + fmt(view_.battery) + " %: going to charge"});
}

void RobotBook::deplete(Out& out, double now) {
  note(out, "Battery depleted: out of service");
  if (reserved_) reserved_.reset();
  next_.reset();
  return_queue(out, FailureReason::battery_depleted, "battery at 0 %", now);
  const bool landing = running_ && running_->kind == JobKind::landing;
  if (running_ && !landing) out.push_back(Abort{running_->offer.mission, FailureReason::battery_depleted, "battery at 0 %"});
  set_status(out, RobotStatus::failure, now);
  if (!view_.airborne || landing) return;  // on the ground, or coming down already
  // In the air: it comes down where it is, once what it runs has stopped.
  MissionOffer here = self_.model->can_do("emergencyLanding")
                        ? MissionOffer{self_.name + ":emergencyLanding", "emergencyLanding", {}, 600.0, {}, {}}
                        : MissionOffer{self_.name + ":emergencyLanding", land_at_task, {{"here", view_.position}}, 600.0, {}, {}};
  if (running_) next_ = Job{JobKind::landing, std::move(here), 0, {}, {}, false, false};
  else come_down(out, now);
}

robot::Actions RobotBook::on_charge_needed(const ChargeTicket& ticket, double battery, const std::string& reason,
                                           double now) {
  Out out;
  if (view_.status == RobotStatus::failure) {
    out.push_back(CancelCharge{ticket.request, "the robot is out of service"});
    return out;
  }
  MissionOffer offer{ticket.request, "lowBattery", {{ticket.spot, ticket.position}}, 3600.0, {}, {}};
  // A UAV flies to its spot only when it gets there: one that cannot comes down (or stays down) where it is safe.
  const double needed =
    self_.model->category == Category::uav && !settings_.sabotage_ignores_reach ? landing_energy(offer) : 0.0;
  if (needed > view_.battery - settings_.landing_reserve) {
    out.push_back(CancelCharge{ticket.request, "out of reach of the UAV"});
    out.push_back(OutOfReach{view_.battery, needed, "the charging spot " + ticket.spot + " is out of reach"});
    if (!view_.airborne) {
      note(out, "The charging spot " + ticket.spot + " is out of reach at " + fmt(view_.battery) + " %; staying here");
      return out;
    }
    note(out, "The charging spot " + ticket.spot + " is out of reach at " + fmt(view_.battery) + " %; landing first");
    if (running_ && running_->kind != JobKind::landing)
      out.push_back(Abort{running_->offer.mission, FailureReason::low_battery, "battery " + fmt(battery) + " %: landing"});
    else if (!running_) come_down(out, now);
    return out;
  }
  queue_first(out, Job{JobKind::charging, std::move(offer), 0, {}, ticket, false, false}, FailureReason::low_battery,
              "battery " + fmt(battery) + " % (" + reason + "): going to charge", now);
  return out;
}

robot::Actions RobotBook::on_charge_finished(const std::string& request, bool full, double battery, double) {
  Out out;
  note(out, full ? "Battery full (" + fmt(battery) + " %)" : "Charging stopped at " + fmt(battery) + " %");
  // A lapsed reservation or session ends the charging sequence too (a completed one ends it via the spot).
  if (!full && running_ && running_->kind == JobKind::charging && running_->ticket.request == request)
    out.push_back(ChargingDone{request, false, "the charging spot was given up"});
  return out;
}

robot::Actions RobotBook::on_charge_complete(const std::string& request, bool full, const std::string& reason) {
  Out out;
  if (running_ && running_->kind == JobKind::charging && running_->ticket.request == request)
    out.push_back(ChargingDone{request, full, reason});
  return out;
}

robot::Actions RobotBook::on_executor_restarted(const std::string& why, double now) {
  if (!running_) return {};
  return on_ended(running_->offer.mission, false, FailureReason::failure, "executor crashed: " + why, 0.0, now);
}

robot::Actions RobotBook::on_battery_restarted() {
  Out out;
  if (running_ && running_->kind == JobKind::charging)
    out.push_back(Abort{running_->offer.mission, FailureReason::failure, "battery manager restarted"});
  return out;
}

// -- the world --

robot::Actions RobotBook::on_attached(const Position& position, double yaw, bool airborne, double battery, double now) {
  view_.battery = battery;
  return on_motion(position, yaw, airborne, now);
}

robot::Actions RobotBook::on_motion(const Position& position, double yaw, bool airborne, double now) {
  view_.position = position;
  view_.yaw = yaw;
  view_.airborne = airborne;
  Out out;
  publish(out, now);
  if (idle_in_the_air() && !landing_retry_armed_) come_down(out, now);
  return out;
}

// -- timers and recovery --

robot::Actions RobotBook::on_timer(const RobotTimer& t, double now) {
  Out out;
  switch (t.kind) {
    case RobotTimerKind::unlock: unlock(out, t.mission, t.auction, now); break;
    case RobotTimerKind::report: report_again(out, t.mission, t.auction, now); break;
    case RobotTimerKind::shortage: on_shortage(out, now); break;
    case RobotTimerKind::landing:
      landing_retry_armed_ = false;
      if (idle_in_the_air()) come_down(out, now);
      break;
  }
  return out;
}

// A robot that does not answer (mute) keeps its timers for when it answers again: each comes back after a
// report period (a report only while it is owed).
robot::Actions RobotBook::postpone(const RobotTimer& t, double now) {
  Out out;
  if (t.kind != RobotTimerKind::report || unacked_.count({t.mission, t.auction}))
    out.push_back(RobotTimer{t.kind, now + settings_.report_period, t.mission, t.auction});
  return out;
}

robot::Actions RobotBook::recover(const std::vector<WorkRecord>& records, double) {
  Out out;
  if (records.empty()) return out;
  const auto state = replay(records);
  for (const auto& r : state.acknowledged) acknowledged_[{r.mission, r.auction}] = r;
  for (const auto& r : state.unacknowledged) keep_outcome(r);
  for (const auto& r : state.interrupted) {
    note(out, "I was running " + r.mission + " when I stopped; reporting it failed");
    WorkRecord ended = r;
    ended.kind = WorkRecord::Kind::ended;
    ended.ok = false;
    ended.reason = FailureReason::restarted;
    ended.detail = "the robot's agent restarted while running it";
    journal(out, ended);
    keep_outcome(ended);
  }
  for (const auto& [key, outcome] : unacked_) out.push_back(FindOwner{outcome.record.owner, key.first, key.second});
  return out;
}

} // namespace hemuro::planning
