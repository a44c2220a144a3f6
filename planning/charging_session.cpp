#include "planning/charging_session.hpp"

#include "planning/number_text.hpp"

#include <algorithm>
#include <cstdio>

namespace hemuro::planning {

double charging_eta(const Position& robot, const Position& spot, double speed) {
  return speed > 0 ? distance_2d(robot, spot) * 1.5 / speed : 60.0;
}

ChargingSession::ChargingSession(std::string robot, double bid_window, double award_window, bool close_when_answered)
  : robot_(std::move(robot)), bid_window_(bid_window), award_window_(award_window),
    close_when_answered_(close_when_answered) {}

void ChargingSession::on_asked(const std::string& request, std::size_t stations) {
  if (phase_ == Phase::bidding && request == request_) asked_ = stations;
}

bool ChargingSession::answered_by_all() const {
  return close_when_answered_ && phase_ == Phase::bidding && asked_ > 0 && answered_.size() >= asked_;
}

charge::Actions ChargingSession::to_idle(charge::Actions out) {
  phase_ = Phase::idle;
  offers_.clear();
  reservation_ = {};
  ++phase_id_;
  return out;
}

charge::Actions ChargingSession::begin(const std::string& why, double now) {
  charge::Actions out;
  if (phase_ != Phase::idle) return out;
  request_ = robot_ + "#" + std::to_string(++requests_);
  phase_ = Phase::bidding;
  offers_.clear();
  asked_ = 0;
  answered_.clear();
  out.emplace_back(charge::Log{charge::Milestone::requested, why});
  out.emplace_back(charge::SendRequests{request_});
  out.emplace_back(charge::Timer{ChargeTimerKind::close_bids, now + bid_window_, request_, 0});
  return out;
}

charge::Actions ChargingSession::on_offer(const SpotOffer& offer) {
  charge::Actions out;
  if (phase_ != Phase::bidding) return out;
  if (std::any_of(offers_.begin(), offers_.end(),
                  [&](const SpotOffer& o) { return o.station == offer.station && o.spot == offer.spot; }))
    return out;  // the same offer twice (a repeated message)
  answered_.insert(offer.station);
  SpotOffer o = offer;
  o.arrival = arrivals_++;
  offers_.push_back(o);
  out.emplace_back(charge::Note{"I received a bid from " + o.station + " (" + o.spot + ", cost " + number_text(o.cost) + ")"});
  return out;
}

charge::Actions ChargingSession::close_bids(const std::string& request, const Position& robot, double speed,
                                            double now) {
  if (phase_ != Phase::bidding || request != request_) return {};
  phase_ = Phase::awarding;
  return award_best(robot, speed, now);
}

charge::Actions ChargingSession::award_best(const Position& robot, double speed, double now) {
  charge::Actions out;
  const auto best = choose_spot(offers_);
  if (!best) {
    out.emplace_back(charge::Note{"No charging spot available; asking again at the next check"});
    out.emplace_back(charge::Log{charge::Milestone::no_offer, {}});
    return to_idle(std::move(out));
  }
  awarded_ = *best;
  offers_.erase(std::find_if(offers_.begin(), offers_.end(),
                             [&](const SpotOffer& o) { return o.arrival == best->arrival; }));
  out.emplace_back(charge::SendAward{request_, best->station, best->spot, charging_eta(robot, best->position, speed)});
  out.emplace_back(charge::Timer{ChargeTimerKind::award_window, now + award_window_, request_, ++awards_});
  return out;
}

charge::Actions ChargingSession::on_refusal(const std::string& request, const std::string& station,
                                            const std::string& reason, const Position& robot, double speed,
                                            double now) {
  if (phase_ == Phase::bidding && request == request_) {
    answered_.insert(station);  // it has no spot for us: an answer all the same
    return {};
  }
  if (phase_ != Phase::awarding || request != request_ || awarded_.station != station) return {};
  charge::Actions out;
  out.emplace_back(charge::Note{station + " declined: " + reason});
  auto next = award_best(robot, speed, now);
  out.insert(out.end(), next.begin(), next.end());
  return out;
}

charge::Actions ChargingSession::award_window_passed(const std::string& request, std::uint32_t award,
                                                     const Position& robot, double speed, double now) {
  if (phase_ != Phase::awarding || request != request_ || award != awards_) return {};
  charge::Actions out;
  out.emplace_back(charge::Note{"No answer from " + awarded_.station + " within the award window"});
  out.emplace_back(charge::SendWithdraw{request_, awarded_.station});
  auto next = award_best(robot, speed, now);
  out.insert(out.end(), next.begin(), next.end());
  return out;
}

charge::Actions ChargingSession::on_accept(const SpotReservationInfo& r, double now) {
  charge::Actions out;
  if (phase_ != Phase::awarding || r.request != request_) return out;
  phase_ = Phase::reserved;
  reservation_ = r;
  out.emplace_back(charge::Log{charge::Milestone::granted, r.spot});
  out.emplace_back(charge::Note{"Charging spot " + r.spot + " reserved; heading there"});
  out.emplace_back(charge::Timer{ChargeTimerKind::lapse, std::max(now, r.reserved_until), request_, ++phase_id_});
  out.emplace_back(charge::Granted{r});
  return out;
}

charge::Actions ChargingSession::on_docked(const std::string& request, double fill_time, double now) {
  charge::Actions out;
  if (phase_ != Phase::reserved || request != request_) return out;
  phase_ = Phase::docked;
  charging_ = false;
  out.emplace_back(charge::Log{charge::Milestone::arrived, {}});
  out.emplace_back(charge::SendArrived{request_});
  // Bounded: twice the time to fill up, plus a minute.
  out.emplace_back(charge::Timer{ChargeTimerKind::lapse, now + 2.0 * fill_time + 60.0, request_, ++phase_id_});
  out.emplace_back(charge::Timer{ChargeTimerKind::arrival_retry, now + arrival_retry_period, request_, phase_id_});
  return out;
}

void ChargingSession::on_charging(const std::string& request) {
  if (phase_ == Phase::docked && request == request_) charging_ = true;
}

charge::Actions ChargingSession::arrival_retry(const std::string& request, std::uint32_t phase_id, double now) {
  charge::Actions out;
  if (request != request_ || phase_id != phase_id_ || phase_ != Phase::docked || charging_) return out;
  out.emplace_back(charge::SendArrived{request_});
  out.emplace_back(charge::Timer{ChargeTimerKind::arrival_retry, now + arrival_retry_period, request_, phase_id_});
  return out;
}

charge::Actions ChargingSession::lapse(const std::string& request, std::uint32_t phase_id) {
  charge::Actions out;
  if (request != request_ || phase_id != phase_id_) return out;
  if (phase_ == Phase::reserved) {
    out.emplace_back(charge::Note{"Never reached spot " + reservation_.spot + " in time; the reservation lapsed"});
    out.emplace_back(charge::SendAbort{request_, "reservation lapsed"});
    out.emplace_back(charge::Log{charge::Milestone::aborted, "reservation lapsed"});
  } else if (phase_ == Phase::docked) {
    out.emplace_back(charge::Note{"No end of charging from " + reservation_.spot + "; giving up the spot"});
    out.emplace_back(charge::SendAbort{request_, "charging took too long"});
    out.emplace_back(charge::Log{charge::Milestone::aborted, "charging took too long"});
  } else {
    return out;
  }
  out.emplace_back(charge::Finished{request_, false});
  return to_idle(std::move(out));
}

charge::Actions ChargingSession::on_complete(const std::string& request, bool full, const std::string& reason) {
  charge::Actions out;
  if (request != request_ || (phase_ != Phase::docked && phase_ != Phase::reserved)) return out;
  out.emplace_back(charge::Log{full ? charge::Milestone::completed : charge::Milestone::aborted, reason});
  out.emplace_back(charge::Finished{request_, full});
  return to_idle(std::move(out));
}

charge::Actions ChargingSession::cancel(const std::string& request, const std::string& reason) {
  charge::Actions out;
  if (request != request_ || (phase_ != Phase::reserved && phase_ != Phase::docked)) return out;
  out.emplace_back(charge::SendAbort{request_, reason});
  out.emplace_back(charge::Log{charge::Milestone::aborted, reason});
  return to_idle(std::move(out));
}

} // namespace hemuro::planning
