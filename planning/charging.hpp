#pragma once
// Charging-spot selection and reservation, without actors: which spot a
// station offers, which offer a robot takes, and the life of a reservation.

#include "planning/category.hpp"
#include "planning/position.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::planning {

struct SpotSpec {
  std::string name;                   // e.g. "CStation1/Spot1"
  Position position;                  // world frame [m]
  std::vector<Category> categories;   // robots it can charge
  std::vector<std::string> models;    // empty: any model of those categories
  double max_rate = 0.0;              // [%/s] supply limit; 0: the robot model's own rate
};

bool spot_accepts(const SpotSpec& spot, Category category, const std::string& model);

// A station's price for a spot: fixed cost + planar distance robot -> spot.
double spot_offer_cost(double fixed_cost, const Position& robot, const Position& spot);

struct SpotOffer {
  std::string station;
  std::string spot;
  Position position;
  double cost = 0.0;
  std::uint64_t arrival = 0;  // order received by the robot
};

// The robot takes the cheapest offer (the nearest spot), ties to the earliest.
std::optional<SpotOffer> choose_spot(const std::vector<SpotOffer>& offers);

// One spot's reservation state. Times are simulated seconds.
class SpotReservation {
public:
  enum class State { free, reserved, occupied };

  State state() const { return state_; }
  const std::string& robot() const { return robot_; }
  const std::string& request() const { return request_; }
  double expires_at() const { return expires_at_; }

  // free -> reserved for `robot` until `expires_at` (it must arrive by then).
  bool reserve(const std::string& robot, const std::string& request, double expires_at);
  // reserved -> occupied, by the robot holding the reservation.
  bool arrive(const std::string& request);
  // reserved/occupied -> free (charging complete, aborted, or the robot failed).
  bool release(const std::string& request);
  // reserved and past its expiry -> free; returns whether it released.
  bool expire(double now);

private:
  State state_ = State::free;
  std::string robot_;
  std::string request_;
  double expires_at_ = 0.0;
};

} // namespace hemuro::planning
