#include "planning/charging.hpp"

#include <algorithm>

namespace hemuro::planning {

bool spot_accepts(const SpotSpec& spot, Category category, const std::string& model) {
  if (std::find(spot.categories.begin(), spot.categories.end(), category) == spot.categories.end()) return false;
  return spot.models.empty() || std::find(spot.models.begin(), spot.models.end(), model) != spot.models.end();
}

double spot_offer_cost(double fixed_cost, const Position& robot, const Position& spot) {
  return fixed_cost + distance_2d(robot, spot);
}

std::optional<SpotOffer> choose_spot(const std::vector<SpotOffer>& offers) {
  if (offers.empty()) return std::nullopt;
  return *std::min_element(offers.begin(), offers.end(), [](const SpotOffer& a, const SpotOffer& b) {
    return a.cost != b.cost ? a.cost < b.cost : a.arrival < b.arrival;
  });
}

bool SpotReservation::reserve(const std::string& robot, const std::string& request, double expires_at) {
  if (state_ != State::free) return false;
  state_ = State::reserved;
  robot_ = robot;
  request_ = request;
  expires_at_ = expires_at;
  return true;
}

bool SpotReservation::arrive(const std::string& request) {
  if (state_ != State::reserved || request != request_) return false;
  state_ = State::occupied;
  return true;
}

bool SpotReservation::release(const std::string& request) {
  if (state_ == State::free || request != request_) return false;
  state_ = State::free;
  robot_.clear();
  request_.clear();
  expires_at_ = 0.0;
  return true;
}

bool SpotReservation::expire(double now) {
  if (state_ != State::reserved || now < expires_at_) return false;
  return release(request_);
}

} // namespace hemuro::planning
