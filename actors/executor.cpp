#include "actors/robot_modules.hpp"

#include "planning/estimate.hpp"

#include <caf/atom.hpp>

#include <cstdio>
#include <optional>

namespace hemuro::actors {

namespace {

using step_atom = caf::atom_constant<caf::atom("stepdone")>;
using deadline_atom = caf::atom_constant<caf::atom("deadline")>;

using ExecutorIface = proto::ExecutorModule::extend<caf::reacts_to<step_atom, std::uint64_t, std::uint32_t>,
                                                    caf::reacts_to<deadline_atom, std::uint64_t>>;

using planning::ActionKind;

std::string fmt(double v, const char* f = "%.1f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

proto::FailureReason classify(const std::string& failure) {
  auto starts = [&](const char* p) { return failure.rfind(p, 0) == 0; };
  if (starts("unreachable")) return proto::FailureReason::unreachable;
  if (starts("stuck")) return proto::FailureReason::stuck;
  if (starts("timeout")) return proto::FailureReason::timeout;
  if (starts("stopped") || starts("replaced")) return proto::FailureReason::cancelled;
  return proto::FailureReason::failure;
}

class Executor : public ActorBase<ExecutorIface> {
public:
  Executor(caf::actor_config& cfg, Environment env, ExecutorConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::executor, config.robot.name), config_(std::move(config)) {}

  behavior_type make_behavior() override {
    return {
      [this](const proto::ExecuteMission& cmd) { begin(cmd); },
      [](const proto::InjectFault& f) { crash(f); },
      [this](const proto::AbortExecution& a) {
        if (!run_ || (!a.mission.empty() && a.mission != run_->cmd.offer.mission)) return;
        send(services().world, proto::StopMotion{agent()});
        end(false, a.reason, a.detail);
      },
      [this](const proto::ChargingDone& d) {
        if (!run_ || !run_->waiting_charge || d.request != run_->cmd.reservation.request) return;
        run_->waiting_charge = false;
        if (!d.full) return end(false, proto::FailureReason::failure, "charging ended early: " + d.reason);
        next_step();
      },
      [this](step_atom, std::uint64_t run, std::uint32_t step) {
        if (!run_ || run_->id != run || run_->step != step) return;
        if (run_->waiting_charge) {
          run_->waiting_charge = false;
          return end(false, proto::FailureReason::timeout, "no end of charging within " + fmt(config_.charge_timeout, "%g") + " s");
        }
        const auto& spec = run_->plan.steps[step].spec;
        drain(spec.cost, spec.name);
        if (spec.action == ActionKind::arm) run_->armed = true;
        if (spec.action == ActionKind::disarm) run_->armed = false;
        next_step();
      },
      [this](deadline_atom, std::uint64_t run) {
        if (!run_ || run_->id != run) return;
        send(services().world, proto::StopMotion{agent()});
        end(false, proto::FailureReason::timeout,
            "relative deadline of " + fmt(run_->cmd.offer.deadline, "%g") + " s passed");
      },
    };
  }

private:
  struct Run {
    std::uint64_t id = 0;
    proto::ExecuteMission cmd;
    planning::Plan plan;
    planning::Estimate estimate;
    std::uint32_t step = 0;
    double started = 0.0;
    proto::Position position;
    double floor_z = 0.0;
    bool airborne = false;
    bool armed = false;
    bool waiting_charge = false;
  };

  void begin(const proto::ExecuteMission& cmd) {
    if (run_) end(false, proto::FailureReason::preempted, "replaced by " + cmd.offer.mission);
    const planning::RobotModel& model = *config_.robot.model;
    auto decomposed = planning::decompose(model, {cmd.offer.task, cmd.offer.goals}, config_.robot.base, cmd.robot.airborne);
    Run run;
    run.id = ++runs_;
    run.cmd = cmd;
    run.started = now();
    run.position = cmd.robot.position;
    run.airborne = cmd.robot.airborne;
    run.floor_z = cmd.robot.airborne ? 0.0 : cmd.robot.position.z;
    run_ = std::move(run);
    if (auto* err = std::get_if<planning::DecompositionError>(&decomposed))
      return end(false, proto::FailureReason::failure, "cannot decompose: " + err->reason);
    run_->plan = std::get<planning::Plan>(std::move(decomposed));
    if (cmd.charging) planning::start_at_the_spot(model, run_->plan, cmd.robot.position, cmd.robot.airborne);
    say("Executing " + cmd.offer.mission + " (" + cmd.offer.task + ", " + std::to_string(run_->plan.steps.size()) +
        " steps)");
    if (!cmd.charging)
      delayed_send(this, after(cmd.offer.deadline), deadline_atom::value, run_->id);
    const planning::StartState start{cmd.robot.position, cmd.robot.airborne, false, cmd.robot.battery};
    const auto legs = planning::motion_legs(run_->plan, start);
    proto::PlanLegs query{agent(), {}};
    for (const auto& leg : legs) query.legs.push_back({leg.from, leg.to, leg.airborne});
    const std::uint64_t id = run_->id;
    request(services().world, after(5.0), std::move(query))
      .then(
        [this, id, start](const proto::LegPlans& plans) {
          if (!run_ || run_->id != id) return;
          std::vector<planning::LegLength> lengths;
          for (const auto& p : plans.legs) lengths.push_back({p.reachable, p.length, p.reason});
          run_->estimate = planning::estimate(*config_.robot.model, run_->plan, start, lengths);
          start_step();
        },
        [this, id, start, legs](const caf::error&) {
          if (!run_ || run_->id != id) return;
          run_->estimate =
            planning::estimate(*config_.robot.model, run_->plan, start, planning::straight_line_lengths(legs));
          start_step();
        });
  }

  // A step's fixed cost is spent from the battery the world holds.
  void drain(double amount, const std::string& what) {
    if (amount > 0) send(services().world, proto::DrainBattery{agent(), amount, what});
  }

  void trace_step(const planning::AtomicStep& step) {
    history::Event e;
    e.kind = history::Kind::execution_step;
    e.robot = agent();
    e.mission = run_->cmd.offer.mission;
    e.auction = run_->cmd.auction;
    e.name = step.spec.name;
    const auto a = step.spec.action;
    e.reason = a == ActionKind::charge ? "charge"
               : planning::is_travel(a) || a == ActionKind::take_off || a == ActionKind::land ? "travel"
                                                                                                : "task";
    if (step.goal) e.detail = step.goal->name;
    trace(std::move(e));
  }

  void next_step() {
    ++run_->step;
    start_step();
  }

  double step_estimate(std::uint32_t i) const {
    return i < run_->estimate.steps.size() ? run_->estimate.steps[i].duration : 0.0;
  }

  void start_step() {
    if (run_->step >= run_->plan.steps.size()) return end(true, proto::FailureReason::failure, {});
    const std::uint32_t i = run_->step;
    const planning::AtomicStep& step = run_->plan.steps[i];
    const auto& spec = step.spec;
    send(config_.host, proto::ExecutionProgress{run_->cmd.offer.mission, i, static_cast<std::uint32_t>(run_->plan.steps.size()),
                                                spec.name, run_->estimate.energy_from(i),
                                                spec.action == ActionKind::charge});
    if (!spec.message.empty()) say(spec.message);
    trace_step(step);
    switch (spec.action) {
      case ActionKind::drive:
      case ActionKind::drive_home:
        return move(proto::MoveKind::navigate, step.goal->position, spec.name + " " + step.goal->name);
      case ActionKind::fly:
      case ActionKind::fly_home: {
        proto::Position target = step.goal->position;
        target.z = run_->position.z;
        return move(proto::MoveKind::fly_to, target, spec.name + " " + step.goal->name);
      }
      case ActionKind::take_off: {
        proto::Position target = run_->position;
        target.z = run_->floor_z + step.altitude;
        return move(proto::MoveKind::take_off, target, spec.name + " to " + fmt(step.altitude, "%g") + " m");
      }
      case ActionKind::land:
        return move(proto::MoveKind::land, run_->position, spec.name);
      case ActionKind::charge:
        run_->waiting_charge = true;
        delayed_send(this, after(config_.charge_timeout), step_atom::value, run_->id, i);
        return;
      case ActionKind::arm:
      case ActionKind::disarm:
      case ActionKind::timed: {
        const double n = config_.duration_noise;
        delayed_send(this, after(spec.duration * uniform(1.0 - n, 1.0 + n)), step_atom::value, run_->id, i);
        return;
      }
    }
  }

  void move(proto::MoveKind kind, const proto::Position& target, const std::string& what) {
    if (run_->plan.steps[run_->step].spec.message.empty()) say(what);
    const double n = config_.speed_noise;
    const double timeout = 3.0 * step_estimate(run_->step) + 30.0;
    proto::MoveCommand cmd{agent(), kind, target, uniform(1.0 - n, 1.0 + n), timeout};
    const std::uint64_t id = run_->id;
    const std::uint32_t i = run_->step;
    request(services().world, after(timeout + 5.0), std::move(cmd))
      .then(
        [this, id, i, kind, what](const proto::MotionDone& done) {
          if (!run_ || run_->id != id || run_->step != i) return;
          if (!done.ok) return end(false, classify(done.failure), what + ": " + done.failure);
          const proto::Position before = run_->position;
          run_->position = done.position;
          const auto& spec = run_->plan.steps[i].spec;
          if (kind == proto::MoveKind::take_off) {
            run_->airborne = true;
            drain(spec.cost + std::abs(done.position.z - before.z) * spec.cost_per_m, spec.name);
          } else if (kind == proto::MoveKind::land) {
            run_->airborne = false;
            run_->floor_z = done.position.z;
            drain(spec.cost, spec.name);
          } else {
            drain(spec.cost, spec.name);
          }
          next_step();
        },
        [this, id, i, what](const caf::error& err) {
          if (!run_ || run_->id != id || run_->step != i) return;
          end(false, proto::FailureReason::failure, what + ": the world did not answer (" + to_string(err) + ")");
        });
  }

  void end(bool ok, proto::FailureReason reason, std::string detail) {
    Run run = std::move(*run_);
    run_.reset();
    const double took = now() - run.started;
    if (ok) say("Finished " + run.cmd.offer.mission + " in " + fmt(took) + " s");
    send(config_.host,
         proto::ExecutionEnded{run.cmd.offer.mission, run.cmd.auction, ok, reason, std::move(detail), took, run.airborne});
  }

  void release_handles() override {
    config_ = {};
    run_.reset();
  }

  ExecutorConfig config_;
  std::optional<Run> run_;
  std::uint64_t runs_ = 0;
};

} // namespace

proto::ExecutorModule spawn_executor(caf::actor_system& sys, Environment env, ExecutorConfig config) {
  return spawn_counted<Executor>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
