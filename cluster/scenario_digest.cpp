#include "cluster/scenario_digest.hpp"

#include <cstdint>
#include <cstdio>

namespace hemuro::cluster {

namespace {

class Fnv {
public:
  void add(const std::string& s) {
    for (const char c : s) byte(static_cast<unsigned char>(c));
    byte(0);
  }
  void add(double x) {
    char text[64];
    std::snprintf(text, sizeof text, "%.9g", x);
    add(std::string{text});
  }
  void add(const planning::Position& p) {
    add(p.x);
    add(p.y);
    add(p.z);
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

private:
  void byte(unsigned char b) {
    h_ ^= b;
    h_ *= 1099511628211ULL;
  }
  std::uint64_t h_ = 14695981039346656037ULL;
};

} // namespace

std::string scenario_digest(const config::Scenario& s) {
  Fnv f;
  f.add(s.name);
  for (const auto& r : s.robots) {
    f.add(r.name);
    f.add(r.model);
    f.add(r.start.value);
    f.add(r.yaw);
    f.add(r.battery);
  }
  for (const auto& st : s.stations) {
    f.add(st.name);
    f.add(st.position.value);
    f.add(static_cast<double>(st.spots.size()));
  }
  for (const auto& m : s.missions) {
    f.add(m.id);
    f.add(m.task);
    f.add(m.owner);
    f.add(m.deadline);
    f.add(m.offer_at);
    for (const auto& g : m.goals) f.add(g.value);
  }
  f.add(s.auction.bid_window);
  f.add(s.auction.award_window);
  f.add(s.status_period);
  f.add(s.control_rate);
  return f.hex();
}

} // namespace hemuro::cluster
