#include "actors/robot_agent.hpp"

#include "protocols/directory.hpp"
#include "protocols/task_module.hpp"

#include <caf/atom.hpp>
#include <caf/typed_response_promise.hpp>

#include <cstdio>
#include <deque>
#include <optional>

namespace hemuro::actors {

namespace {

using unlock_atom = caf::atom_constant<caf::atom("unlock")>;

using AgentIface =
  proto::RobotPublic::extend_with<proto::ModuleHost>::extend<caf::reacts_to<unlock_atom, std::string, std::uint32_t>>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class RobotAgent : public ActorBase<AgentIface> {
public:
  RobotAgent(caf::actor_config& cfg, Environment env, RobotAgentConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::agent, config.robot.name), config_(std::move(config)),
      snap_(config_.initial) {}

  behavior_type make_behavior() override {
    set_exit_handler([this](caf::exit_msg& msg) { on_exit(msg); });
    spawn_module(Module::bidder);
    spawn_module(Module::executor);
    spawn_module(Module::battery);
    spawn_module(Module::reporter);
    join();
    return {
      // -- Contract-Net participant --
      [this](const proto::CallForProposals& c) { on_cfp(c); },
      [this](const proto::AcceptProposal& a) { on_accept(a); },
      [](const proto::RejectProposal&) {},
      [this](const proto::StartMission& s) { on_start(s); },
      [this](const proto::CancelMission& c) { on_cancel(c); },
      // -- task module --
      [this](const proto::AddTask& t) -> caf::result<proto::TaskAck> { return on_add_task(t); },
      [this](const proto::AddEmergency& e) { on_emergency(e); },
      // -- charging client: the battery manager's conversation --
      [this](const proto::ChargeBid& m) { send(battery_, m); },
      [this](const proto::ChargeRefusal& m) { send(battery_, m); },
      [this](const proto::ChargeAccept& m) { send(battery_, m); },
      [this](const proto::ChargeDelivered& m) { send(battery_, m); },
      [this](const proto::ChargeComplete& m) {
        send(battery_, m);
        if (running_ && running_->kind == JobKind::charging && running_->reservation.request == m.request)
          send(executor_, proto::ChargingDone{m.request, m.full, m.reason});
      },
      // -- world --
      [this](const proto::MotionUpdate& u) {
        last_motion_ = u;
        snap_.position = u.position;
        snap_.yaw = u.yaw;
        snap_.airborne = u.airborne;
        send(battery_, u);
        publish();
      },
      // -- fault injection --
      [this](const proto::InjectFault& f) { inject(f); },
      // -- modules --
      [this](const proto::ExecutionProgress& p) { on_progress(p); },
      [this](const proto::ExecutionEnded& e) { on_ended(e); },
      [this](const proto::ConsumeEnergy& c) { send(battery_, c); },
      [this](const proto::BatteryLevel& b) { on_battery(b); },
      [this](const proto::ChargeNeeded& n) { on_charge_needed(n); },
      [this](const proto::ChargeFinished& f) {
        say(f.full ? "Battery full (" + fmt(f.battery) + " %)" : "Charging stopped at " + fmt(f.battery) + " %");
        // A lapsed reservation or session ends the charging sequence too (a completed one ends it via the spot).
        if (!f.full && running_ && running_->kind == JobKind::charging && running_->reservation.request == f.request)
          send(executor_, proto::ChargingDone{f.request, false, "the charging spot was given up"});
      },
      [this](unlock_atom, const std::string& mission, std::uint32_t auction) {
        if (!reserved_ || reserved_->offer.mission != mission || reserved_->auction != auction) return;
        say("No start for " + mission + " in time; available again");
        reserved_.reset();
        set_status(proto::RobotStatus::available);
      },
    };
  }

private:
  enum class Module { bidder, executor, battery, reporter };
  enum class JobKind { auctioned, direct, emergency, charging };

  struct Job {
    JobKind kind = JobKind::auctioned;
    proto::MissionOffer offer;
    std::uint32_t auction = 0;
    std::string owner_name;
    proto::MissionInitiator owner;   // null for the robot's own jobs
    proto::ChargeAccept reservation; // charging only
    bool cancelled_by_owner = false;
  };

  proto::RobotPublic self_handle() { return caf::actor_cast<proto::RobotPublic>(this); }
  proto::ModuleHost host_handle() { return caf::actor_cast<proto::ModuleHost>(this); }

  // -- modules and their supervision --

  void spawn_module(Module m) {
    const Environment& e = env();
    switch (m) {
      case Module::bidder:
        bidder_ = spawn_bidder(system(), e, {config_.robot, config_.bid, 0.5 * config_.bid_window});
        link_to(bidder_);
        break;
      case Module::executor:
        executor_ = spawn_executor(system(), e, {config_.robot, host_handle(), config_.speed_noise, config_.duration_noise, 600.0});
        link_to(executor_);
        break;
      case Module::battery:
        battery_ = spawn_battery_manager(system(), e,
                                         {config_.robot, host_handle(), self_handle(), snap_.battery, config_.battery_rule,
                                          config_.battery_check_period, config_.charge_bid_window,
                                          config_.charge_award_window});
        link_to(battery_);
        if (last_motion_) send(battery_, *last_motion_);  // its odometer baseline
        break;
      case Module::reporter:
        reporter_ = spawn_status_reporter(system(), e, {snap_, config_.status_period});
        link_to(reporter_);
        break;
    }
  }

  std::optional<Module> module_of(const caf::actor_addr& who) const {
    if (who == bidder_.address()) return Module::bidder;
    if (who == executor_.address()) return Module::executor;
    if (who == battery_.address()) return Module::battery;
    if (who == reporter_.address()) return Module::reporter;
    return std::nullopt;
  }

  void on_exit(caf::exit_msg& msg) {
    auto m = module_of(msg.source);
    if (!m) return quit(msg.reason);  // our supervisor (or the runtime) ends us
    auto& times = restarts_[static_cast<std::size_t>(*m)];
    times.push_back(now());
    while (!times.empty() && times.front() < now() - config_.restart_window) times.pop_front();
    const char* names[] = {"bidder", "executor", "battery manager", "status reporter"};
    if (static_cast<int>(times.size()) > config_.max_restarts) {
      say(std::string{"The "} + names[static_cast<int>(*m)] + " crashed too often; giving up");
      set_status(proto::RobotStatus::failure);
      return quit(msg.reason);
    }
    say(std::string{"The "} + names[static_cast<int>(*m)] + " crashed (" + to_string(msg.reason) + "); restarting it");
    spawn_module(*m);
    if (*m == Module::executor && running_) {
      on_ended(proto::ExecutionEnded{running_->offer.mission, running_->auction, false, proto::FailureReason::failure,
                                     "executor crashed: " + to_string(msg.reason), 0.0});
    } else if (*m == Module::battery && running_ && running_->kind == JobKind::charging) {
      send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::failure,
                                            "battery manager restarted"});
    }
  }

  // The target crashes by throwing, as a real fault would: its supervisor sees an abnormal exit.
  void inject(const proto::InjectFault& f) {
    say("Fault injected into " + f.target + (f.reason.empty() ? "" : " (" + f.reason + ")"));
    if (f.target == "agent") crash(f);
    if (f.target == "executor") return send(executor_, f);
    if (f.target == "bidder") return send(bidder_, f);
    if (f.target == "battery") return send(battery_, f);
    if (f.target == "reporter") return send(reporter_, f);
    say("No module named '" + f.target + "' (executor, bidder, battery, reporter, agent)");
  }

  // -- registration --

  void join() {
    request(services().directory, after(5.0),
            proto::RegisterRobot{{agent(), snap_.category, snap_.model, self_handle()}})
      .then([this](bool ok) { if (!ok) say("The directory refused the name " + agent()); },
            [this](const caf::error& err) { say("The directory did not answer the registration: " + to_string(err)); });
    request(services().world, after(5.0), proto::Attach{agent(), caf::actor_cast<proto::MotionSubscriber>(this)})
      .then(
        [this](const proto::AttachAck& ack) {
          if (!ack.ok) return say("The world does not know me: " + ack.reason);
          snap_.position = ack.state.position;
          snap_.yaw = ack.state.yaw;
          snap_.airborne = ack.state.airborne;
          last_motion_ = ack.state;
          send(battery_, ack.state);
          publish();
        },
        [this](const caf::error& err) { say("The world did not answer: " + to_string(err)); });
  }

  // -- the blackboard --

  void publish() {
    snap_.time = now();
    send(reporter_, snap_);
  }

  void set_status(proto::RobotStatus s) {
    if (snap_.status == proto::RobotStatus::failure) return;
    snap_.status = s;
    snap_.mission = running_ ? running_->offer.mission : reserved_ ? reserved_->offer.mission : std::string{};
    publish();
  }

  bool can_take_work() const {
    return snap_.status == proto::RobotStatus::available && !snap_.charge_pending && !reserved_ && !running_ && !next_;
  }

  std::string busy_reason() const {
    if (snap_.charge_pending) return "busy: charging requested";
    return "busy: " + std::string{proto::to_string(snap_.status)} + (snap_.mission.empty() ? "" : " " + snap_.mission);
  }

  void refuse(const proto::MissionInitiator& owner, const std::string& mission, std::uint32_t auction, std::string why,
              double delay = 0.0) {
    delayed_send(owner, after(delay), proto::Refusal{mission, auction, agent(), self_handle(), std::move(why)});
  }

  // -- Contract-Net --

  void on_cfp(const proto::CallForProposals& c) {
    const double latency = uniform(config_.bid_latency_min, config_.bid_latency_max);
    if (!can_take_work()) return refuse(c.owner, c.offer.mission, c.auction, busy_reason(), latency);
    request(bidder_, after(0.5 * c.bid_window), proto::EstimateOffer{c.offer, snap_})
      .then(
        [this, c, latency](const proto::BidEstimate& est) {
          if (!est.propose) return refuse(c.owner, c.offer.mission, c.auction, est.refusal, latency);
          say("Bidding " + fmt(est.price) + " for " + c.offer.mission + " (" + fmt(est.energy) + " %, " +
              fmt(est.duration) + " s)");
          delayed_send(c.owner, after(latency),
                       proto::Proposal{c.offer.mission, c.auction, agent(), self_handle(), est.price, est.energy,
                                       est.duration});
        },
        [this, c, latency](const caf::error& err) {
          refuse(c.owner, c.offer.mission, c.auction, "bidder unavailable: " + to_string(err), latency);
        });
  }

  void on_accept(const proto::AcceptProposal& a) {
    if (!can_take_work()) return refuse(a.owner, a.offer.mission, a.auction, busy_reason());
    request(bidder_, after(0.5 * config_.award_window), proto::EstimateOffer{a.offer, snap_})
      .then(
        [this, a](const proto::BidEstimate& est) {
          if (!can_take_work()) return refuse(a.owner, a.offer.mission, a.auction, busy_reason());
          if (!est.propose) return refuse(a.owner, a.offer.mission, a.auction, est.refusal);
          reserved_ = Job{JobKind::auctioned, a.offer, a.auction, a.owner_name, a.owner, {}, false};
          set_status(proto::RobotStatus::reserved);
          say("I won " + a.offer.mission + "; confirming");
          delayed_send(this, after(2.0 * config_.award_window), unlock_atom::value, a.offer.mission, a.auction);
          send(a.owner, proto::Confirm{a.offer.mission, a.auction, agent(), self_handle(), est.energy, est.duration});
        },
        [this, a](const caf::error& err) {
          refuse(a.owner, a.offer.mission, a.auction, "bidder unavailable: " + to_string(err));
        });
  }

  void on_start(const proto::StartMission& s) {
    if (!reserved_ || reserved_->offer.mission != s.mission || reserved_->auction != s.auction) {
      auto owner = caf::actor_cast<proto::MissionInitiator>(current_sender());
      if (owner)
        send(owner, proto::Failure{s.mission, s.auction, agent(), proto::FailureReason::cancelled,
                                   "not reserved for it (the reservation lapsed or was dropped)"});
      return;
    }
    Job job = std::move(*reserved_);
    reserved_.reset();
    run(std::move(job));
  }

  void on_cancel(const proto::CancelMission& c) {
    if (reserved_ && reserved_->offer.mission == c.mission && reserved_->auction == c.auction) {
      reserved_.reset();
      set_status(proto::RobotStatus::available);
      return;
    }
    if (running_ && running_->offer.mission == c.mission && running_->auction == c.auction) {
      running_->cancelled_by_owner = true;
      send(executor_, proto::AbortExecution{c.mission, c.reason, "cancelled by its owner"});
    }
  }

  // -- task module --

  caf::result<proto::TaskAck> on_add_task(const proto::AddTask& t) {
    if (!can_take_work()) return proto::TaskAck{t.offer.mission, false, busy_reason()};
    auto rp = make_response_promise<proto::TaskAck>();
    request(bidder_, after(0.5 * config_.award_window), proto::EstimateOffer{t.offer, snap_})
      .then(
        [this, t, rp](const proto::BidEstimate& est) mutable {
          if (!can_take_work() || !est.propose) {
            rp.deliver(proto::TaskAck{t.offer.mission, false, est.propose ? busy_reason() : est.refusal});
            return;
          }
          rp.deliver(proto::TaskAck{t.offer.mission, true, {}});
          run(Job{JobKind::direct, t.offer, t.auction, t.owner_name, t.owner, {}, false});
        },
        [t, rp](const caf::error& err) mutable {
          rp.deliver(proto::TaskAck{t.offer.mission, false, "bidder unavailable: " + to_string(err)});
        });
    return rp;
  }

  void on_emergency(const proto::AddEmergency& e) {
    say("Emergency " + e.offer.mission + " (" + e.offer.task + ") from " + e.owner_name);
    queue_first(Job{JobKind::emergency, e.offer, e.auction, e.owner_name, e.owner, {}, false},
                proto::FailureReason::preempted, "pre-empted by emergency " + e.offer.mission);
  }

  // Runs `job` now, or as soon as the running job has stopped (which it is asked to).
  void queue_first(Job job, proto::FailureReason reason, const std::string& why) {
    if (reserved_) {
      say("Dropping my reservation of " + reserved_->offer.mission);
      reserved_.reset();
    }
    if (running_) {
      if (next_ && next_->kind != JobKind::charging && next_->owner)
        send(next_->owner, proto::Failure{next_->offer.mission, next_->auction, agent(), reason, why});
      next_ = std::move(job);
      send(executor_, proto::AbortExecution{running_->offer.mission, reason, why});
      return;
    }
    run(std::move(job));
  }

  void run(Job job) {
    running_ = std::move(job);
    const bool charging = running_->kind == JobKind::charging;
    set_status(charging ? proto::RobotStatus::charging : proto::RobotStatus::executing);
    send(executor_, proto::ExecuteMission{running_->offer, running_->auction, snap_, charging, running_->reservation});
  }

  // -- module reports --

  void on_progress(const proto::ExecutionProgress& p) {
    if (!running_ || running_->offer.mission != p.mission) return;
    if (running_->kind == JobKind::charging) {
      if (p.docking) send(battery_, proto::Docked{running_->reservation.request});
      return;
    }
    send(battery_, proto::MissionEnergy{p.remaining_energy});
  }

  void on_ended(const proto::ExecutionEnded& e) {
    if (!running_ || running_->offer.mission != e.mission) return;
    Job job = std::move(*running_);
    running_.reset();
    if (job.kind == JobKind::charging) {
      if (!e.ok) send(battery_, proto::CancelCharge{job.reservation.request, e.detail});
    } else {
      send(battery_, proto::MissionEnergy{0.0});
      if (job.owner && !job.cancelled_by_owner) {
        if (e.ok) send(job.owner, proto::InformDone{job.offer.mission, job.auction, agent(), e.execution_time});
        else send(job.owner, proto::Failure{job.offer.mission, job.auction, agent(), e.reason, e.detail});
      }
    }
    set_status(proto::RobotStatus::available);
    if (next_) {
      Job n = std::move(*next_);
      next_.reset();
      run(std::move(n));
    }
  }

  void on_battery(const proto::BatteryLevel& b) {
    const bool changed = b.level != snap_.battery || b.charge_pending != snap_.charge_pending;
    const bool charging_requested = b.charge_pending && !snap_.charge_pending;
    snap_.battery = b.level;
    snap_.charge_pending = b.charge_pending;
    if (b.level <= 0.0 && snap_.status != proto::RobotStatus::failure) return deplete();
    if (charging_requested) redirect_for_charging();
    if (changed) publish();
  }

  // A robot that goes low in the middle of a mission gives it back at once
  // (its owner re-auctions it) instead of finishing it on a failing battery.
  void redirect_for_charging() {
    if (reserved_) {
      say("Dropping my reservation of " + reserved_->offer.mission + ": going to charge");
      reserved_.reset();
      set_status(proto::RobotStatus::available);
    }
    if (!running_ || (running_->kind != JobKind::auctioned && running_->kind != JobKind::direct)) return;
    say("Redirecting " + running_->offer.mission + ": battery " + fmt(snap_.battery) + " %, going to charge");
    send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::low_battery,
                                          "battery " + fmt(snap_.battery) + " %: going to charge"});
  }

  void deplete() {
    say("Battery depleted: out of service");
    if (reserved_) reserved_.reset();
    next_.reset();
    if (running_) send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::battery_depleted,
                                                      "battery at 0 %"});
    set_status(proto::RobotStatus::failure);
    if (snap_.airborne && config_.robot.model->can_do("emergencyLanding"))
      next_ = Job{JobKind::emergency, proto::MissionOffer{agent() + ":emergencyLanding", "emergencyLanding", {}, 600.0, {}, {}},
                  0, agent(), {}, {}, false};
  }

  void on_charge_needed(const proto::ChargeNeeded& n) {
    proto::MissionOffer offer{n.reservation.request, "lowBattery", {{n.reservation.spot_name, n.reservation.spot_position}},
                              3600.0, {}, {}};
    Job job{JobKind::charging, std::move(offer), 0, agent(), {}, n.reservation, false};
    queue_first(std::move(job), proto::FailureReason::low_battery,
                "battery " + fmt(n.battery) + " % (" + n.reason + "): going to charge");
  }

  RobotAgentConfig config_;
  proto::RobotSnapshot snap_;
  proto::BidderModule bidder_;
  proto::ExecutorModule executor_;
  proto::BatteryModule battery_;
  proto::StatusReporterModule reporter_;
  std::array<std::deque<double>, 4> restarts_;
  std::optional<Job> reserved_;
  std::optional<Job> running_;
  std::optional<Job> next_;
  std::optional<proto::MotionUpdate> last_motion_;
};

} // namespace

proto::RobotPublic spawn_robot_agent(caf::actor_system& sys, Environment env, RobotAgentConfig config) {
  return spawn_counted<RobotAgent>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
