#pragma once
// How many missions the dashboard lets in from outside a run (issue 23: 1,500 were accepted in 1.1 s,
// and the run then grew for hours re-offering them): each client (its address) at most `rate`
// missions per second on average, `burst` at once; and at most `max_open` of the missions added from
// outside open at a time, across all clients. A mission counts as open from its request until its
// owner refuses it or the run records its end. Beyond either bound the dashboard answers 429 with
// the message. Thread-safe (requests on the server's workers, ends from the live pump's thread).
//
//   request --reserve(client, mission, now)--> IntakeGate --nullopt: go on / message: 429
//   owner refused --release(mission)--------->
//   live pump --observe(event)---------------> (mission_completed, mission_failed, mission_cancelled release)

#include "history/event.hpp"

#include <cstddef>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

namespace hemuro::web {

struct IntakeLimits {
  double rate = 2.0;             // [missions/s] per client, sustained
  double burst = 10.0;           // [missions] per client at once
  std::size_t max_open = 100;    // missions added from outside and not ended, all clients together
};

class IntakeGate {
public:
  explicit IntakeGate(IntakeLimits limits = {});

  // Why `client` may not add `mission` at `now` [s, any steady origin], or nullopt: then it counts as open.
  std::optional<std::string> reserve(const std::string& client, const std::string& mission, double now);
  void release(const std::string& mission);
  void observe(const history::Event& event);

  std::size_t open() const;
  const IntakeLimits& limits() const { return limits_; }

private:
  struct Bucket {
    double tokens = 0.0;
    double at = 0.0;             // [s] when tokens was last brought up to date
  };
  IntakeLimits limits_;
  mutable std::mutex mutex_;
  std::map<std::string, Bucket> buckets_;   // by client; full ones are forgotten when there are many
  std::set<std::string> open_;
};

} // namespace hemuro::web
