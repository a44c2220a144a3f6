#pragma once
// When a robot bids on a call for proposals, and at what price (thesis 4.1.4.1
// and the original's rules): it must match the filters (category, model),
// be able to decompose the task, be available, afford the estimated energy
// and finish within the relative deadline.

#include "planning/estimate.hpp"
#include "planning/refusal.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hemuro::planning {

struct OfferFilter {
  std::vector<Category> categories;  // empty: any category
  std::vector<std::string> models;   // empty: any model
};

struct BidParams {
  double alpha = 0.5;           // weight of energy against time in the price
  double battery_reserve = 0.0; // [%] kept aside: bid only if energy + reserve <= battery
  double low_battery = 0.0;     // [%] at or below this level a robot takes no new mission (it must charge)
  bool finish_above_low = false; // calibrated estimates: bid only if the mission ends above low_battery
};

struct BidDecision {
  bool propose = false;
  std::string refusal;  // why not, when !propose
  double price = 0.0;
  double short_of_battery = 0.0;  // [%] refused for its battery: the energy the mission needs; else 0
  RefusalKind kind = RefusalKind::other;  // why not, as a kind
};

// Filters that need no estimate; returns the refusal reason.
std::optional<std::string> filter_refusal(const RobotModel& model, const OfferFilter& filter);

// Decision on an estimate; `deadline` is the mission's relative deadline [s].
BidDecision decide_bid(const Estimate& estimate, double battery, double deadline, const BidParams& params);

} // namespace hemuro::planning
