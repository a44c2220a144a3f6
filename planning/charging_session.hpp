#pragma once
// A robot's side of a charging auction and the life of the spot it wins
// (protocols/charging.hpp draws the conversation), as a pure state machine:
// events in, actions out, like the owner's MissionBook.
//
//   idle --begin--> bidding --window closes, offers--> awarding --accept--> reserved --docked--> docked --complete--> idle
//   bidding --window closes, no offer--> idle (no_offer: asked again at the next check)
//     (close_when_answered: the bids close as soon as every station asked has answered, bid or refusal)
//   awarding --refusal | award window passes--> the cheapest offer left (choose_spot); none left --> idle (no_offer)
//     (a station that did not answer in time is told to free what it may have reserved: its answer may be lost)
//   reserved --lapse: never arrived--> idle;  docked --lapse: charging never ended--> idle
//   reserved | docked --cancel--> idle (the spot is told, so it is free again)
//   docked, the battery not rising --arrival_retry (every 5 s)--> ChargeArrived again (a lost one costs 5 s)

#include "planning/charging.hpp"

#include <set>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::planning {

struct SpotReservationInfo {
  std::string request;
  std::string station;
  std::string spot;                 // "Station/Spot"
  Position position;                // [m] where to dock
  double max_rate = 0.0;            // [%/s] the spot's supply limit; 0: the robot's own rate
  double reserved_until = 0.0;      // [s] the robot must arrive by then
};

enum class ChargeTimerKind : std::uint8_t { close_bids, award_window, lapse, arrival_retry };

namespace charge {

struct Timer { ChargeTimerKind kind{}; double at = 0.0; std::string request; std::uint32_t token = 0; };
struct SendRequests { std::string request; };                                   // to every station
struct SendAward { std::string request; std::string station; std::string spot; double eta = 0.0; };
struct SendArrived { std::string request; };                                    // to the reserved spot
struct SendAbort { std::string request; std::string reason; };                  // to the reserved spot
struct SendWithdraw { std::string request; std::string station; };              // to a station that did not answer
struct Granted { SpotReservationInfo reservation; };                            // the robot goes there
struct Finished { std::string request; bool full = false; };                    // charging is over
enum class Milestone : std::uint8_t { requested, no_offer, granted, arrived, completed, aborted };
struct Log { Milestone milestone{}; std::string detail; };
struct Note { std::string text; };

using Action = std::variant<Timer, SendRequests, SendAward, SendArrived, SendAbort, SendWithdraw, Granted, Finished, Log, Note>;
using Actions = std::vector<Action>;

} // namespace charge

class ChargingSession {
public:
  enum class Phase : std::uint8_t { idle, bidding, awarding, reserved, docked };

  ChargingSession(std::string robot, double bid_window, double award_window, bool close_when_answered = false);

  Phase phase() const { return phase_; }
  bool active() const { return phase_ != Phase::idle; }
  const std::string& request() const { return request_; }
  const SpotReservationInfo& reservation() const { return reservation_; }

  // Starts an auction (only when idle): the request is "<robot>#<n>".
  charge::Actions begin(const std::string& why, double now);
  // The request went to `stations` stations: with close_when_answered, their answers close the bids.
  void on_asked(const std::string& request, std::size_t stations);
  charge::Actions on_offer(const SpotOffer& offer);
  // Every station asked has answered the current request (close_when_answered): the caller closes the bids.
  bool answered_by_all() const;
  charge::Actions on_refusal(const std::string& request, const std::string& station, const std::string& reason,
                             const Position& robot, double speed, double now);
  charge::Actions on_accept(const SpotReservationInfo& reservation, double now);
  // The robot reached the spot: charging starts; `fill_time` [s] bounds how long it may take.
  charge::Actions on_docked(const std::string& request, double fill_time, double now);
  // The battery rises while docked: the spot got the arrival, no more retries.
  void on_charging(const std::string& request);
  charge::Actions on_complete(const std::string& request, bool full, const std::string& reason);
  charge::Actions cancel(const std::string& request, const std::string& reason);

  // The timers: the robot's position and speed price the award's ETA.
  charge::Actions close_bids(const std::string& request, const Position& robot, double speed, double now);
  charge::Actions award_window_passed(const std::string& request, std::uint32_t offer, const Position& robot,
                                      double speed, double now);
  charge::Actions lapse(const std::string& request, std::uint32_t phase_id);
  charge::Actions arrival_retry(const std::string& request, std::uint32_t phase_id, double now);
  static constexpr double arrival_retry_period = 5.0;  // [s]

private:
  charge::Actions award_best(const Position& robot, double speed, double now);
  charge::Actions to_idle(charge::Actions out);

  std::string robot_;
  double bid_window_;
  double award_window_;
  bool close_when_answered_;
  std::size_t asked_ = 0;           // stations the current request went to (0: not known yet)
  std::set<std::string> answered_;  // stations that answered it, with a bid or a refusal
  Phase phase_ = Phase::idle;
  std::string request_;
  std::uint64_t requests_ = 0;
  std::vector<SpotOffer> offers_;   // not yet tried, in arrival order
  std::uint64_t arrivals_ = 0;
  std::uint32_t awards_ = 0;        // tells an award window of the current award from an old one
  bool charging_ = false;           // docked, and the battery rose
  SpotOffer awarded_;
  std::uint32_t phase_id_ = 0;      // tells a lapse of the current phase from an old one
  SpotReservationInfo reservation_;
};

// Time to reach `spot` at `speed` [m/s], with a margin for the planned path's detours.
double charging_eta(const Position& robot, const Position& spot, double speed);

} // namespace hemuro::planning
