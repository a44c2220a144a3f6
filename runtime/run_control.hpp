#pragma once
// Requests to a run from outside its actors (the dashboard's threads, a test),
// carried into the actor system by the thread that drives the run, the only one
// that may touch CAF's testing scheduler (between the scheduler's steps; in real
// time, on the driver's rounds). Missions go through the mission owners' intake
// (protocols/intake.hpp), exactly as any other client's: no side door.
//
//   any thread --submit(owner, spec)---------> RunControl ==driving thread==> FindOwner, SubmitMission
//   any thread --withdraw(owner, id, why)----> RunControl ==================> FindOwner, WithdrawMission
//   any thread --missions()------------------> RunControl ==================> ListMissions to every owner
//   any thread --history()-------------------> RunControl ==================> GetHistory to the recorder
//   any thread --pause(bool), stop()---------> flags the driver reads (pausing: virtual time only)
//
// Every answer is a future; once the run has ended (close()), waiting and later
// requests fail with RunEnded. No CAF here: the carrying is runtime's
// (runtime/control_gateway.hpp).

#include "history/event.hpp"
#include "planning/mission.hpp"

#include <atomic>
#include <cstdint>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace hemuro::runtime {

struct IntakeReply {
  std::string mission;
  bool accepted = false;
  std::string reason;           // when refused, the owner's words
};

// A mission as its owner holds it (ListMissions).
struct OwnedMission {
  std::string owner;
  planning::MissionSpec spec;
  std::string phase;            // waiting | announced | awarding | executing | completed | failed | cancelled
  std::uint32_t auction = 0;
  std::string executor;
  std::int32_t reallocations = 0;
  std::string end_reason;
};

class RunEnded : public std::runtime_error {
public:
  RunEnded() : std::runtime_error("the run has ended") {}
};

class RunControl {
public:
  struct Submit {
    std::string owner;
    planning::MissionSpec spec;
    std::promise<IntakeReply> answer;
  };
  struct Withdraw {
    std::string owner;
    std::string mission;
    std::string reason;
    std::promise<IntakeReply> answer;
  };
  struct ListAll {
    std::promise<std::vector<OwnedMission>> answer;
  };
  struct FetchHistory {
    std::promise<history::History> answer;
  };
  using Request = std::variant<Submit, Withdraw, ListAll, FetchHistory>;

  explicit RunControl(bool can_pause = true) : can_pause_(can_pause) {}

  // -- from any thread --
  std::future<IntakeReply> submit(std::string owner, planning::MissionSpec spec);
  std::future<IntakeReply> withdraw(std::string owner, std::string mission, std::string reason);
  std::future<std::vector<OwnedMission>> missions();
  std::future<history::History> history();
  // false (and nothing changes) where the clock cannot pause: a real-time run.
  bool pause(bool paused);
  bool paused() const { return paused_.load(std::memory_order_acquire); }
  bool can_pause() const { return can_pause_.load(std::memory_order_acquire); }
  void stop() { stop_.store(true, std::memory_order_release); }
  bool stop_requested() const { return stop_.load(std::memory_order_acquire); }
  bool ended() const { return closed_.load(std::memory_order_acquire); }

  // -- the driving thread's side --
  bool has_requests() const { return pending_.load(std::memory_order_acquire); }
  std::vector<Request> take_requests();
  void set_can_pause(bool can) { can_pause_.store(can, std::memory_order_release); }
  // The run has ended: every request still waiting, and every later one, fails with RunEnded.
  void close();

private:
  template <class R>
  void enqueue(R request);

  mutable std::mutex mutex_;
  std::vector<Request> requests_;
  std::atomic<bool> pending_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> can_pause_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> closed_{false};
};

// Fails a request's promise with RunEnded.
void fail_request(RunControl::Request& request);

} // namespace hemuro::runtime
