#pragma once
// Scripted stand-ins for the other side of a conversation. Each records what
// it received, with the simulated time, so that tests can check who was told
// what and when.

#include "protocols/directory.hpp"
#include "protocols/robot.hpp"

#include <caf/actor_system.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hemuro::test_support {

struct Received {
  double time = 0.0;
  std::string what;  // e.g. "cfp M1 #1", "accept M1 #1", "start M1 #1", "cancel M1 #2"
};

using Journal = std::shared_ptr<std::vector<Received>>;

inline int count(const Journal& j, const std::string& what) {
  int n = 0;
  for (const auto& r : *j) n += r.what == what;
  return n;
}

inline double first_time(const Journal& j, const std::string& what) {
  for (const auto& r : *j)
    if (r.what == what) return r.time;
  return -1.0;
}

// A robot that bids a fixed price after a fixed latency and then behaves as scripted.
struct FakeRobotScript {
  std::string name;
  planning::Category category = planning::Category::ugv;
  std::string model = "fake";
  double price = 1.0;
  double latency = 0.01;     // [s] before its proposal leaves
  bool bids = true;
  enum class OnAccept { confirm, refuse, ignore } on_accept = OnAccept::confirm;
  enum class OnStart { done, fail, ignore } on_start = OnStart::done;
  double work = 1.0;         // [s] from start to InformDone / Failure
  proto::FailureReason failure = proto::FailureReason::low_battery;
};

proto::RobotPublic spawn_fake_robot(caf::actor_system& sys, FakeRobotScript script, proto::Directory directory,
                                    caf::actor_clock::time_point origin, Journal journal);

// A mission owner that records what robots answer.
proto::MissionInitiator spawn_fake_owner(caf::actor_system& sys, caf::actor_clock::time_point origin, Journal journal);

// A charging client that records what stations and spots tell it.
proto::ChargingClient spawn_fake_charging_client(caf::actor_system& sys, caf::actor_clock::time_point origin,
                                                 Journal journal, std::shared_ptr<proto::ChargeAccept> last_accept);

} // namespace hemuro::test_support
