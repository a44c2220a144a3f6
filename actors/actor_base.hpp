#pragma once
// The base of every hemuro actor: simulated time, seeded random streams, the
// agent name it logs under, tracing to the run's recorder, the seeded link
// faults on messages between agents, and message counting. Spawn actors
// through spawn_counted so that what they receive is counted.

#include "actors/environment.hpp"
#include "protocols/faults.hpp"

#include <caf/actor_system.hpp>
#include <caf/mailbox_element.hpp>
#include <caf/typed_event_based_actor.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>

namespace hemuro::actors {

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name, ActorKind kind, std::uint64_t stream = 0);

// hemuro actors alive in this process (constructed, not yet destroyed): zero between runs.
std::size_t live_actors();
namespace detail {
void count_actor(int change);
}

// The longest timer an actor sets [s]: far beyond any run, far below the clock's overflow.
inline constexpr double max_timer_seconds = 1e9;

template <class Interface>
class ActorBase : public Interface::base {
public:
  using super = typename Interface::base;

  ActorBase(caf::actor_config& cfg, Environment env, ActorKind kind, std::string agent)
    : super(cfg), env_(std::move(env)), kind_(kind), agent_(std::move(agent)),
      rng_(stream_seed(env_.run->seed, agent_, kind)), link_rng_(stream_seed(env_.run->seed, agent_, kind, 1)) {
    detail::count_actor(+1);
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

  ~ActorBase() override { detail::count_actor(-1); }

  // Once the actor has terminated: the handles it holds to other actors are let go, so that actors
  // holding each other (a station and its spots, an agent and its modules, the directory and what
  // it lists) are freed when the run ends rather than kept alive by each other.
  void on_exit() override {
    release_handles();
    env_.services = {};
    super::on_exit();
  }

  ActorKind kind() const { return kind_; }
  const std::string& agent() const { return agent_; }
  const Environment& env() const { return env_; }
  const Services& services() const { return env_.services; }
  const RunContext& run_context() const { return *env_.run; }

  // Simulated seconds since the start of the run.
  double now() const {
    return std::chrono::duration<double>(this->clock().now() - env_.run->origin).count() * env_.run->time_scale;
  }

  // A simulated duration as the actor clock's timespan (for delayed_send and request timeouts).
  caf::timespan after(double seconds) const {
    const double clock_seconds = std::clamp(seconds, 0.0, max_timer_seconds) / env_.run->time_scale;
    return std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(clock_seconds));
  }

  std::mt19937_64& rng() { return rng_; }

protected:
  // Drops every handle to another actor this actor keeps beyond its environment.
  virtual void release_handles() {}

public:
  double uniform(double lo, double hi) { return lo == hi ? lo : std::uniform_real_distribution<double>(lo, hi)(rng_); }

  // Fault injection: crash as a real fault would.
  [[noreturn]] static void crash(const proto::InjectFault& f) {
    throw std::runtime_error("injected fault" + (f.reason.empty() ? std::string{} : ": " + f.reason));
  }

  // Whether lines of `level` reach the event log (make costly lines only then).
  bool logs(LogLevel level) const { return env_.run->log_level <= level; }

  // A line for the event log, as `[agent] text`.
  void say(std::string text) {
    if (logs(LogLevel::info)) this->send(env_.services.logger, proto::LogLine{agent_, std::move(text)});
  }
  void say_debug(std::string text) {
    if (logs(LogLevel::debug)) this->send(env_.services.logger, proto::LogLine{agent_, std::move(text)});
  }

  // An event for the run's history, stamped now; `again`: one that may have been traced before
  // (protocols/trace.hpp).
  void trace(history::Event event, bool again = false) {
    if (!env_.services.recorder || !traced(env_.run->trace_level, event.kind)) return;
    event.time = now();
    this->send(env_.services.recorder, proto::Trace{std::move(event), again});
  }

  // An actor's life event (started, restarted, down) for the run's history.
  void trace_actor(history::Kind kind, const std::string& name, const std::string& reason) {
    history::Event e;
    e.kind = kind;
    e.name = name;
    e.reason = reason;
    trace(std::move(e));
  }

  // A message to another agent, `latency` seconds from now, through the run's seeded link
  // faults (drop, delay, duplicate, reorder).
  template <class Handle, class Message>
  void tell(const Handle& dest, Message msg, double latency = 0.0) {
    const LinkFaults& faults = env_.run->link_faults;
    if (!dest) return;
    if (!faults.any()) {
      if (latency > 0) this->delayed_send(dest, after(latency), std::move(msg));
      else this->send(dest, std::move(msg));
      return;
    }
    auto& counters = *env_.run->counters;
    if (faults.drop > 0 && chance(faults.drop)) {
      counters.dropped.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    double delay = faults.delay > 0 ? unit() * faults.delay : 0.0;
    if (delay > 0) counters.delayed.fetch_add(1, std::memory_order_relaxed);
    delay += latency;
    if (faults.reorder > 0 && chance(faults.reorder)) {
      counters.reordered.fetch_add(1, std::memory_order_relaxed);
      delay += unit() * std::max(1.0, 2.0 * faults.delay);
    }
    if (faults.duplicate > 0 && chance(faults.duplicate)) {
      counters.duplicated.fetch_add(1, std::memory_order_relaxed);
      this->delayed_send(dest, after(delay + unit() * std::max(0.5, faults.delay)), msg);
    }
    if (delay > 0) this->delayed_send(dest, after(delay), std::move(msg));
    else this->send(dest, std::move(msg));
  }

private:
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(link_rng_); }
  bool chance(double p) { return unit() < p; }

  Environment env_;
  ActorKind kind_;
  std::string agent_;
  std::mt19937_64 rng_;
  std::mt19937_64 link_rng_;  // apart, so that link faults do not change the run's other draws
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
