#include "runtime/run_control.hpp"

#include <utility>

namespace hemuro::runtime {

template <class R>
void RunControl::enqueue(R request) {
  std::lock_guard lock(mutex_);
  Request r{std::move(request)};
  if (closed_.load(std::memory_order_acquire)) return fail_request(r);
  requests_.push_back(std::move(r));
  pending_.store(true, std::memory_order_release);
}

std::future<IntakeReply> RunControl::submit(std::string owner, planning::MissionSpec spec) {
  Submit s{std::move(owner), std::move(spec), {}};
  auto answer = s.answer.get_future();
  enqueue(std::move(s));
  return answer;
}

std::future<IntakeReply> RunControl::withdraw(std::string owner, std::string mission, std::string reason) {
  Withdraw w{std::move(owner), std::move(mission), std::move(reason), {}};
  auto answer = w.answer.get_future();
  enqueue(std::move(w));
  return answer;
}

std::future<std::vector<OwnedMission>> RunControl::missions() {
  ListAll l;
  auto answer = l.answer.get_future();
  enqueue(std::move(l));
  return answer;
}

std::future<history::History> RunControl::history() {
  FetchHistory h;
  auto answer = h.answer.get_future();
  enqueue(std::move(h));
  return answer;
}

bool RunControl::pause(bool paused) {
  if (!can_pause()) return false;
  paused_.store(paused, std::memory_order_release);
  return true;
}

std::vector<RunControl::Request> RunControl::take_requests() {
  std::lock_guard lock(mutex_);
  pending_.store(false, std::memory_order_release);
  return std::exchange(requests_, {});
}

void RunControl::close() {
  std::vector<Request> left;
  {
    std::lock_guard lock(mutex_);
    closed_.store(true, std::memory_order_release);
    pending_.store(false, std::memory_order_release);
    left = std::exchange(requests_, {});
  }
  for (auto& r : left) fail_request(r);
}

void fail_request(RunControl::Request& request) {
  std::visit([](auto& r) { r.answer.set_exception(std::make_exception_ptr(RunEnded{})); }, request);
}

} // namespace hemuro::runtime
