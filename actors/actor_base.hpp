#pragma once
// The base of every hemuro actor: simulated time, a seeded random stream,
// the agent name it logs under, and message counting. Spawn actors through
// spawn_counted so that what they receive is counted.

#include "actors/environment.hpp"
#include "protocols/faults.hpp"

#include <caf/actor_system.hpp>
#include <caf/mailbox_element.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <chrono>
#include <cstdint>
#include <random>
#include <string>

namespace hemuro::actors {

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name, ActorKind kind);

template <class Interface>
class ActorBase : public Interface::base {
public:
  using super = typename Interface::base;

  ActorBase(caf::actor_config& cfg, Environment env, ActorKind kind, std::string agent)
    : super(cfg), env_(std::move(env)), kind_(kind), agent_(std::move(agent)),
      rng_(stream_seed(env_.run->seed, agent_, kind)) {
    // A handler that throws ends the actor with the exception's text as its exit reason.
    this->set_exception_handler([](caf::scheduled_actor*, std::exception_ptr& e) -> caf::error {
      try {
        std::rethrow_exception(e);
      } catch (const std::exception& x) {
        return caf::make_error(caf::sec::runtime_error, x.what());
      } catch (...) {
        return caf::make_error(caf::sec::runtime_error, "unknown exception");
      }
    });
  }

  ActorKind kind() const { return kind_; }
  const std::string& agent() const { return agent_; }
  const Environment& env() const { return env_; }
  const Services& services() const { return env_.services; }

  // Simulated seconds since the start of the run.
  double now() const {
    return std::chrono::duration<double>(this->clock().now() - env_.run->origin).count() * env_.run->time_scale;
  }

  // A simulated duration as the actor clock's timespan (for delayed_send and request timeouts).
  caf::timespan after(double seconds) const {
    const double clock_seconds = std::max(0.0, seconds) / env_.run->time_scale;
    return std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(clock_seconds));
  }

  std::mt19937_64& rng() { return rng_; }
  double uniform(double lo, double hi) { return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(rng_); }

  // Fault injection: crash as a real fault would.
  [[noreturn]] static void crash(const proto::InjectFault& f) {
    throw std::runtime_error("injected fault" + (f.reason.empty() ? std::string{} : ": " + f.reason));
  }

  // A line for the event log, as `[agent] text`.
  void say(std::string text) { this->send(env_.services.logger, proto::LogLine{agent_, std::move(text)}); }

private:
  Environment env_;
  ActorKind kind_;
  std::string agent_;
  std::mt19937_64 rng_;
};

// Counts every message the actor receives from another actor.
template <class Impl>
class Counted final : public Impl {
public:
  using Impl::Impl;

  void enqueue(caf::mailbox_element_ptr what, caf::execution_unit* host) override {
    if (what && what->sender != this->ctrl())
      this->env().run->counters->received[static_cast<std::size_t>(this->kind())].fetch_add(
        1, std::memory_order_relaxed);
    Impl::enqueue(std::move(what), host);
  }
};

template <class Impl, class Spawner, class... Args>
auto spawn_counted(Spawner& spawner, Args&&... args) {
  return spawner.template spawn<Counted<Impl>>(std::forward<Args>(args)...);
}

} // namespace hemuro::actors
