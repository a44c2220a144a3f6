#include "web/intake_gate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hemuro::web {

namespace {

constexpr std::size_t max_buckets = 4096;  // clients remembered; beyond, those with a full bucket are forgotten

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

} // namespace

IntakeGate::IntakeGate(IntakeLimits limits) : limits_(limits) {
  if (!(limits_.rate > 0) || !std::isfinite(limits_.rate) || !(limits_.burst >= 1) || !std::isfinite(limits_.burst))
    throw std::invalid_argument("the dashboard's intake needs a rate > 0 and a burst of at least 1 mission");
}

std::optional<std::string> IntakeGate::reserve(const std::string& client, const std::string& mission, double now) {
  std::lock_guard lock(mutex_);
  if (open_.size() >= limits_.max_open)
    return "at most " + std::to_string(limits_.max_open) + " missions added from outside may be open at once (" +
           std::to_string(open_.size()) + " are): wait until some have ended";
  if (buckets_.size() >= max_buckets)
    for (auto it = buckets_.begin(); it != buckets_.end();)
      it = it->second.tokens + (now - it->second.at) * limits_.rate >= limits_.burst ? buckets_.erase(it) : std::next(it);
  auto [it, fresh] = buckets_.try_emplace(client, Bucket{limits_.burst, now});
  Bucket& b = it->second;
  b.tokens = std::min(limits_.burst, b.tokens + std::max(0.0, now - b.at) * limits_.rate);
  b.at = now;
  if (b.tokens < 1.0)
    return "at most " + number(limits_.rate) + " missions per second (" + number(limits_.burst) +
           " at once) may be added from one client: try again in " + number(std::ceil((1.0 - b.tokens) / limits_.rate * 10) / 10) +
           " s";
  b.tokens -= 1.0;
  open_.insert(mission);
  return std::nullopt;
}

void IntakeGate::release(const std::string& mission) {
  std::lock_guard lock(mutex_);
  open_.erase(mission);
}

void IntakeGate::observe(const history::Event& e) {
  using history::Kind;
  if (e.kind == Kind::mission_completed || e.kind == Kind::mission_failed || e.kind == Kind::mission_cancelled)
    release(e.mission);
}

std::size_t IntakeGate::open() const {
  std::lock_guard lock(mutex_);
  return open_.size();
}

} // namespace hemuro::web
