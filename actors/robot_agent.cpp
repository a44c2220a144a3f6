#include "actors/robot_agent.hpp"

#include "actors/supervisor.hpp"
#include "planning/estimate.hpp"
#include "planning/work_log.hpp"
#include "planning/work_queue.hpp"
#include "protocols/directory.hpp"
#include "protocols/task_module.hpp"
#include "storage/journal.hpp"

#include <caf/atom.hpp>
#include <caf/typed_response_promise.hpp>

#include <cstdio>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace hemuro::actors {

namespace {

using unlock_atom = caf::atom_constant<caf::atom("unlock")>;
using report_atom = caf::atom_constant<caf::atom("report")>;
using shortage_atom = caf::atom_constant<caf::atom("shortage")>;

using AgentIface = proto::RobotPublic::extend_with<proto::ModuleHost>::extend<
  caf::reacts_to<unlock_atom, std::string, std::uint32_t>, caf::reacts_to<report_atom, std::string, std::uint32_t>,
  caf::reacts_to<shortage_atom>>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

constexpr double forever = std::numeric_limits<double>::infinity();

class RobotAgent : public ActorBase<AgentIface> {
public:
  RobotAgent(caf::actor_config& cfg, Environment env, RobotAgentConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::agent, config.robot.name), config_(std::move(config)),
      snap_(config_.initial) {}

  behavior_type make_behavior() override {
    // Modules are linked (they end with the agent) and monitored: a module killed by an exit
    // message does not report back through the link, but a down message always comes.
    set_exit_handler([this](caf::exit_msg& msg) {
      if (module_of(msg.source) || departed_.erase(msg.source)) return;  // a module: its down message does the work
      quit(msg.reason);  // our supervisor (or the runtime) ends us
    });
    set_down_handler([this](caf::down_msg& msg) { on_module_down(msg.source, msg.reason); });
    if (run_context().journals) journal_ = run_context().journals->open(agent() + ".robot");
    spawn_module(Module::bidder);
    spawn_module(Module::executor);
    spawn_module(Module::battery);
    spawn_module(Module::reporter);
    join();
    recover();
    return {
      // -- Contract-Net participant --
      [this](const proto::CallForProposals& c) {
        if (muted()) return;
        owners_[c.owner_name] = c.owner;
        on_cfp(c);
      },
      [this](const proto::AcceptProposal& a) {
        if (muted()) return;
        owners_[a.owner_name] = a.owner;
        on_accept(a);
      },
      [](const proto::RejectProposal&) {},
      [this](const proto::StartMission& s) {
        if (!muted()) on_start(s);
      },
      [this](const proto::CancelMission& c) {
        if (!muted()) on_cancel(c);
      },
      [this](const proto::OutcomeAck& a) {
        if (!muted()) on_ack(a);
      },
      [this](const proto::QueryMission& q) {
        if (muted()) return;
        owners_[q.owner_name] = q.owner;
        on_query(q);
      },
      // -- task module --
      [this](const proto::AddTask& t) -> caf::result<proto::TaskAck> {
        if (muted()) return make_response_promise<proto::TaskAck>();  // never answered: the owner times out
        owners_[t.owner_name] = t.owner;
        return on_add_task(t);
      },
      [this](const proto::AddEmergency& e) {
        if (muted()) return;
        owners_[e.owner_name] = e.owner;
        on_emergency(e);
      },
      // -- charging client: the battery manager's conversation --
      [this](const proto::ChargeBid& m) {
        if (!muted()) send(battery_, m);
      },
      [this](const proto::ChargeRefusal& m) {
        if (!muted()) send(battery_, m);
      },
      [this](const proto::ChargeAccept& m) {
        if (!muted()) send(battery_, m);
      },
      [this](const proto::ChargeComplete& m) {
        if (muted()) return;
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
      [this](const proto::BatteryLevel& b) { on_battery(b); },
      [this](const proto::ChargeNeeded& n) { on_charge_needed(n); },
      [this](const proto::ChargeFinished& f) {
        say(f.full ? "Battery full (" + fmt(f.battery) + " %)" : "Charging stopped at " + fmt(f.battery) + " %");
        // A lapsed reservation or session ends the charging sequence too (a completed one ends it via the spot).
        if (!f.full && running_ && running_->kind == JobKind::charging && running_->reservation.request == f.request)
          send(executor_, proto::ChargingDone{f.request, false, "the charging spot was given up"});
      },
      // -- timers --
      [this](unlock_atom, const std::string& mission, std::uint32_t auction) {
        if (!reserved_ || reserved_->offer.mission != mission || reserved_->auction != auction) return;
        say("No start for " + mission + " in time; available again");
        reserved_.reset();
        if (!running_) set_status(proto::RobotStatus::available);
        else publish();
      },
      [this](report_atom, const std::string& mission, std::uint32_t auction) { report_again(mission, auction); },
      [this](shortage_atom) { on_shortage(); },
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
    proto::ChargeAccept reservation; // charging only
    bool cancelled_by_owner = false;
    bool repeat = false;             // sabotage: the second run of a completed mission
  };

  // The estimates of a job the robot holds (what its queue and its bids are priced from).
  struct Planned {
    double duration = 0.0;         // [s]
    double energy = 0.0;           // [battery %]
    proto::Position end;           // [m] where it leaves the robot
  };

  struct Queued {
    Job job;
    Planned plan;
    double begin_by = 0.0;         // [s] simulated
  };

  // A price for an offer, from where the robot's schedule ends.
  struct Quote {
    bool propose = false;
    std::string refusal;
    bool incapable = false;  // the refusal holds for good: this robot can never do the offer
    double price = 0.0, energy = 0.0, duration = 0.0, wait = 0.0;
    double short_of_battery = 0.0;  // [%] refused for the battery: what the offer needs
    Planned plan;
  };

  struct Outcome {
    planning::WorkRecord record;     // kind ended
    int reports = 0;
  };

  using Key = std::pair<std::string, std::uint32_t>;

  proto::RobotPublic self_handle() { return caf::actor_cast<proto::RobotPublic>(this); }
  proto::ModuleHost host_handle() { return caf::actor_cast<proto::ModuleHost>(this); }
  proto::RobotEntry entry() { return {agent(), snap_.category, snap_.model, self_handle()}; }

  bool muted() const { return now() < muted_until_; }

  // -- modules and their supervision --

  static constexpr const char* module_names[] = {"bidder", "executor", "battery", "reporter"};

  void spawn_module(Module m) {
    const Environment& e = env();
    switch (m) {
      case Module::bidder:
        bidder_ = spawn_bidder(system(), e, {config_.robot, config_.bid, 0.5 * config_.bid_window});
        link_to(bidder_);
        monitor(bidder_);
        break;
      case Module::executor:
        executor_ = spawn_executor(system(), e, {config_.robot, host_handle(), config_.speed_noise, config_.duration_noise, 600.0});
        link_to(executor_);
        monitor(executor_);
        break;
      case Module::battery:
        battery_ = spawn_battery_manager(system(), e,
                                         {config_.robot, host_handle(), self_handle(), snap_.battery, config_.battery_rule,
                                          config_.battery_check_period, config_.charge_bid_window,
                                          config_.charge_award_window, config_.charge_close_when_answered});
        link_to(battery_);
        monitor(battery_);
        if (last_motion_) send(battery_, *last_motion_);
        break;
      case Module::reporter:
        reporter_ = spawn_status_reporter(system(), e, {snap_, entry(), config_.status_period});
        link_to(reporter_);
        monitor(reporter_);
        break;
    }
  }

  caf::actor module_handle(Module m) const {
    switch (m) {
      case Module::bidder: return caf::actor_cast<caf::actor>(bidder_);
      case Module::executor: return caf::actor_cast<caf::actor>(executor_);
      case Module::battery: return caf::actor_cast<caf::actor>(battery_);
      case Module::reporter: return caf::actor_cast<caf::actor>(reporter_);
    }
    return {};
  }

  std::optional<Module> module_of(const caf::actor_addr& who) const {
    for (Module m : {Module::bidder, Module::executor, Module::battery, Module::reporter})
      if (who == module_handle(m).address()) return m;
    return std::nullopt;
  }

  std::optional<Module> module_named(std::string_view name) const {
    for (int m = 0; m < 4; ++m)
      if (name == module_names[m]) return static_cast<Module>(m);
    return std::nullopt;
  }

  void on_module_down(const caf::actor_addr& source, const caf::error& reason) {
    auto m = module_of(source);
    if (!m) return;
    departed_.insert(source);
    const caf::exit_msg msg{source, reason};
    const std::string name = agent() + "/" + module_names[static_cast<int>(*m)];
    trace_actor(history::Kind::actor_down, name, to_string(msg.reason));
    auto& times = restarts_[static_cast<std::size_t>(*m)];
    times.push_back(now());
    while (!times.empty() && times.front() < now() - config_.restart_window) times.pop_front();
    if (static_cast<int>(times.size()) > config_.max_restarts) {
      say("The " + std::string{module_names[static_cast<int>(*m)]} + " crashed too often; giving up");
      set_status(proto::RobotStatus::failure);
      return quit(msg.reason);
    }
    say("The " + std::string{module_names[static_cast<int>(*m)]} + " crashed (" + to_string(msg.reason) +
        "); restarting it");
    spawn_module(*m);
    trace_actor(history::Kind::actor_restarted, name, {});
    if (*m == Module::executor && running_) {
      on_ended(proto::ExecutionEnded{running_->offer.mission, running_->auction, false, proto::FailureReason::failure,
                                     "executor crashed: " + to_string(msg.reason), 0.0});
    } else if (*m == Module::battery && running_ && running_->kind == JobKind::charging) {
      send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::failure,
                                            "battery manager restarted"});
    }
  }

  // Crash and mute are ours to carry out; kill is our supervisor's (or, for a module, ours).
  void inject(const proto::InjectFault& f) {
    if (f.target == agent()) {
      if (f.kind == proto::FaultKind::mute) {
        muted_until_ = f.duration > 0 ? now() + f.duration : forever;
        say("Fault injected: I stop answering" + (f.duration > 0 ? " for " + fmt(f.duration) + " s" : std::string{}));
        return;
      }
      say("Fault injected: crash" + (f.reason.empty() ? "" : " (" + f.reason + ")"));
      crash(f);
    }
    const std::string prefix = agent() + "/";
    const auto m = f.target.rfind(prefix, 0) == 0 ? module_named(f.target.substr(prefix.size())) : std::nullopt;
    if (!m) return say("No module named '" + f.target + "' (executor, bidder, battery, reporter)");
    say("Fault injected into the " + std::string{module_names[static_cast<int>(*m)]} + ": " +
        std::string{proto::to_string(f.kind)});
    if (f.kind == proto::FaultKind::kill) send_exit(module_handle(*m), caf::exit_reason::kill);
    else send(caf::actor_cast<proto::FaultTarget>(module_handle(*m)), f);
  }

  // -- registration and recovery --

  void join() {
    request(services().directory, after(5.0), proto::RegisterRobot{entry()})
      .then([this](bool ok) { if (!ok) say("The directory refused the name " + agent()); },
            [this](const caf::error& err) { say("The directory did not answer the registration: " + to_string(err)); });
    request(services().world, after(5.0), proto::Attach{agent(), caf::actor_cast<proto::MotionSubscriber>(this)})
      .then(
        [this](const proto::AttachAck& ack) {
          if (!ack.ok) return say("The world does not know me: " + ack.reason);
          snap_.position = ack.state.position;
          snap_.yaw = ack.state.yaw;
          snap_.airborne = ack.state.airborne;
          snap_.battery = ack.state.battery;
          last_motion_ = ack.state;
          send(battery_, ack.state);
          publish();
        },
        [this](const caf::error& err) { say("The world did not answer: " + to_string(err)); });
  }

  void journal(const planning::WorkRecord& r) {
    if (journal_) journal_->append(planning::encode(r), r.must_sync());
  }

  // A restarted agent: what it was running is lost (reported as failed), what it reported and
  // was not acknowledged is reported again. A damaged stretch of the journal is named with the missions
  // whose end it may have held (reported as the journal last had them); an unreadable header is a
  // permanent fault.
  void recover() {
    if (!journal_) return;
    storage::JournalRecovery read;
    try {
      read = journal_->recover();
    } catch (const storage::JournalHeaderError& e) {
      throw PermanentFault(e.what());
    }
    std::vector<planning::WorkRecord> records;
    std::vector<std::size_t> decoded_before;  // records decoded before each record read
    for (const auto& line : read.records) {
      decoded_before.push_back(records.size());
      auto r = planning::decode_work(line);
      if (auto* why = std::get_if<std::string>(&r)) say("Skipping a journal record I cannot read: " + *why);
      else records.push_back(std::get<planning::WorkRecord>(r));
    }
    for (const auto& d : read.damage) {
      const auto open = planning::open_before(records, d.after < decoded_before.size() ? decoded_before[d.after] : records.size());
      std::string missions;
      for (const auto& m : open) missions += (missions.empty() ? "" : ", ") + m;
      say("My journal's " + storage::describe(d) + " is damaged" +
          (open.empty() ? std::string{"; no mission I held is in doubt"}
                        : ": missions " + missions + " may have ended there; I report them as my journal last had them"));
    }
    if (!read.kept_aside.empty()) say("The damaged journal is kept as " + read.kept_aside.filename().string());
    if (read.torn_bytes) say("My journal's last record was torn (an unfinished write); it was cut off");
    if (records.empty()) return;
    const auto state = planning::replay(records);
    for (const auto& r : state.acknowledged) acknowledged_[{r.mission, r.auction}] = r;
    for (const auto& r : state.unacknowledged) keep_outcome(r);
    for (const auto& r : state.interrupted) {
      say("I was running " + r.mission + " when I stopped; reporting it failed");
      planning::WorkRecord ended = r;
      ended.kind = planning::WorkRecord::Kind::ended;
      ended.ok = false;
      ended.reason = proto::FailureReason::restarted;
      ended.detail = "the robot's agent restarted while running it";
      journal(ended);
      keep_outcome(ended);
    }
    for (const auto& [key, outcome] : unacked_) resolve_owner_and_report(key);
  }

  // -- the blackboard --

  void publish() {
    snap_.time = now();
    snap_.accepting = can_take_work();
    snap_.free_at = now() + schedule_end().wait;
    send(reporter_, snap_);
  }

  void set_status(proto::RobotStatus s) {
    if (snap_.status == proto::RobotStatus::failure) return;
    const bool changed = snap_.status != s;
    snap_.status = s;
    snap_.mission = running_ ? running_->offer.mission : reserved_ ? reserved_->offer.mission : std::string{};
    publish();
    if (!changed) return;
    history::Event e;
    e.kind = history::Kind::robot_status;
    e.robot = agent();
    e.name = std::string{proto::to_string(s)};
    e.mission = snap_.mission;
    trace(std::move(e));
  }

  bool holds_mission(const std::optional<Job>& job) const {
    return job && job->kind != JobKind::charging && job->kind != JobKind::emergency;
  }
  std::size_t held() const {
    return (reserved_ ? 1 : 0) + (holds_mission(running_) ? 1 : 0) + queue_.size();
  }
  bool can_take_work() const {
    if (saving_for_scarce_ && !snap_.charge_pending) return false;
    if (config_.queue <= 1)
      return snap_.status == proto::RobotStatus::available && !snap_.charge_pending && !reserved_ && !running_ && !next_;
    if (snap_.status == proto::RobotStatus::failure || snap_.status == proto::RobotStatus::charging) return false;
    if (snap_.charge_pending || next_ || reserved_) return false;
    if (running_ && running_->kind != JobKind::auctioned && running_->kind != JobKind::direct) return false;
    return held() < static_cast<std::size_t>(config_.queue);
  }

  // Where, when and with what battery the robot will be free, by its estimates.
  planning::ScheduleEnd schedule_end() const {
    planning::RunningWork work;
    if (holds_mission(running_)) {
      work.busy = true;
      work.until = running_since_ + running_plan_.duration;
      work.energy_left = running_energy_left_;
      work.end = running_plan_.end;
    }
    std::deque<planning::QueuedMission> queued;
    for (const auto& q : queue_) queued.push_back({q.job.offer.mission, q.job.auction, q.plan.duration, q.plan.energy,
                                                   q.plan.end, q.begin_by});
    if (reserved_) queued.push_back({reserved_->offer.mission, reserved_->auction, reserved_plan_.duration,
                                     reserved_plan_.energy, reserved_plan_.end, 0.0});
    return planning::schedule_end(snap_.position, snap_.battery, now(), work, queued);
  }

  // The snapshot the estimates start from: the end of the robot's schedule.
  proto::RobotSnapshot start_snapshot(const planning::ScheduleEnd& end) const {
    proto::RobotSnapshot s = snap_;
    if (held() > 0) {
      s.position = end.position;
      s.airborne = false;
      s.battery = end.battery;
    }
    return s;
  }

  // Why this robot can never do `offer` (its filters exclude the robot, or its model lacks the task), or nothing.
  std::optional<std::string> incapable_of(const proto::MissionOffer& offer) const {
    const planning::RobotModel& model = *config_.robot.model;
    if (auto why = planning::filter_refusal(model, {offer.categories, offer.models})) return why;
    if (!model.can_do(offer.task)) return "model '" + model.name + "' cannot do task '" + offer.task + "'";
    return std::nullopt;
  }

  // Prices `offer` from the end of the schedule with the robot's path oracle; nothing when a leg
  // needs the world (then the bidder asks it).
  std::optional<Quote> quote(const proto::MissionOffer& offer) const {
    const planning::RobotModel& model = *config_.robot.model;
    const auto end = schedule_end();
    const auto start_snap = start_snapshot(end);
    Quote q;
    q.wait = held() > 0 ? end.wait : 0.0;
    if (auto why = incapable_of(offer)) {
      q.refusal = *why;
      q.incapable = true;
      return q;
    }
    auto decomposed = planning::decompose(model, {offer.task, offer.goals}, config_.robot.base, start_snap.airborne);
    if (auto* err = std::get_if<planning::DecompositionError>(&decomposed)) {
      q.refusal = err->reason;
      return q;
    }
    const auto& plan = std::get<planning::Plan>(decomposed);
    const planning::StartState start{start_snap.position, start_snap.airborne, false, start_snap.battery};
    const auto legs = planning::motion_legs(plan, start);
    if (!config_.robot.oracle) return std::nullopt;
    auto lengths = planning::oracle_lengths(*config_.robot.oracle, legs);
    if (!lengths) return std::nullopt;
    const auto est = planning::estimate(model, plan, start, *lengths);
    return decide(est, end, offer.deadline, legs.empty() ? start.position : legs.back().to);
  }

  Quote decide(const planning::Estimate& est, const planning::ScheduleEnd& end, double deadline,
               const proto::Position& finish) const {
    Quote q;
    q.wait = held() > 0 ? end.wait : 0.0;
    const auto d = planning::decide_queued_bid(est, {end.position, held() > 0 ? end.battery : snap_.battery, q.wait},
                                               deadline, config_.bid, held() > 0);
    q.propose = d.propose;
    q.refusal = d.refusal;
    q.price = d.price;
    q.short_of_battery = d.short_of_battery;
    q.energy = est.energy;
    q.duration = est.duration;
    q.plan = {est.duration, est.energy, finish};
    return q;
  }

  // Prices `offer` and calls `then(quote)`: at once from the oracle, or after the bidder asked the world.
  template <class Then>
  void price(const proto::MissionOffer& offer, double bound, Then then) {
    if (auto q = quote(offer)) return then(*q);
    const auto end = schedule_end();
    request(bidder_, after(bound), proto::EstimateOffer{offer, start_snapshot(end)})
      .then(
        [this, then, end, deadline = offer.deadline](const proto::BidEstimate& est) mutable {
          Quote q;
          q.wait = held() > 0 ? end.wait : 0.0;
          if (!est.propose) {
            q.refusal = est.refusal;
            q.short_of_battery = est.short_of_battery;
            return then(q);
          }
          planning::Estimate e;
          e.energy = est.energy;
          e.duration = est.duration;
          q = decide(e, end, deadline, end.position);
          q.plan.end = est.end;
          then(q);
        },
        [then](const caf::error& err) mutable {
          Quote q;
          q.refusal = "bidder unavailable: " + to_string(err);
          then(q);
        });
  }

  std::string busy_reason() const {
    if (snap_.charge_pending) return "busy: charging requested";
    return "busy: " + std::string{proto::to_string(snap_.status)} + (snap_.mission.empty() ? "" : " " + snap_.mission);
  }

  proto::MissionInitiator owner(const std::string& name) const {
    auto it = owners_.find(name);
    return it == owners_.end() ? proto::MissionInitiator{} : it->second;
  }

  void refuse(const std::string& owner_name, const std::string& mission, std::uint32_t auction, std::string why,
              double delay = 0.0, bool incapable = false) {
    tell(owner(owner_name), proto::Refusal{mission, auction, agent(), self_handle(), std::move(why), incapable}, delay);
  }

  // -- Contract-Net --

  void on_cfp(const proto::CallForProposals& c) {
    const double latency = uniform(config_.bid_latency_min, config_.bid_latency_max);
    if (auto why = incapable_of(c.offer)) return refuse(c.owner_name, c.offer.mission, c.auction, *why, latency, true);
    if (!can_take_work()) return refuse(c.owner_name, c.offer.mission, c.auction, busy_reason(), latency);
    price(c.offer, 0.5 * c.bid_window, [this, c, latency](const Quote& q) {
      if (!q.propose) {
        note_shortage(q, c.scarce, c.offer.mission);
        return refuse(c.owner_name, c.offer.mission, c.auction, q.refusal, latency, q.incapable);
      }
      bid_at_ = now();
      if (logs(LogLevel::debug))
        say_debug("Bidding " + fmt(q.price) + " for " + c.offer.mission + " (" + fmt(q.energy) + " %, " +
                  fmt(q.duration) + " s" + (q.wait > 0 ? ", after " + fmt(q.wait) + " s" : std::string{}) + ")");
      tell(c.owner,
           proto::Proposal{c.offer.mission, c.auction, agent(), self_handle(), q.price, q.energy, q.duration, q.wait},
           latency);
    });
  }

  // Calibrated estimates: an idle robot that declines work for its battery, and bids for nothing
  // else within the shortage wait, asks its battery to charge now, between missions. Short for a scarce
  // mission, it asks at once and takes no other work until the charge is under way: few robots can
  // do that one.
  void note_shortage(const Quote& q, bool scarce, const std::string& mission) {
    if (q.short_of_battery <= 0.0 || !config_.bid.finish_above_low || held() > 0) return;
    if (scarce && !saving_for_scarce_) {
      saving_for_scarce_ = true;
      say("Short of battery for " + mission + ", which few robots can do: charging before other work");
      send(battery_, proto::MissionEnergy{0.0, q.short_of_battery});
    }
    shortage_ = shortage_ > 0.0 ? std::min(shortage_, q.short_of_battery) : q.short_of_battery;
    short_at_ = now();
    if (shortage_pending_) return;
    shortage_pending_ = true;
    delayed_send(this, after(config_.shortage_wait), shortage_atom::value);
  }

  void on_shortage() {
    shortage_pending_ = false;
    saving_for_scarce_ = false;
    const double wanted = shortage_;
    shortage_ = 0.0;
    if (bid_at_ >= short_at_ || held() > 0 || !can_take_work()) return;
    send(battery_, proto::MissionEnergy{0.0, wanted});
  }

  void on_accept(const proto::AcceptProposal& a) {
    if (reserved_ && reserved_->offer.mission == a.offer.mission && reserved_->auction == a.auction) {
      // The award came twice: confirm again, nothing changes.
      tell(a.owner, proto::Confirm{a.offer.mission, a.auction, agent(), self_handle(), 0.0, 0.0});
      return;
    }
    if (!can_take_work()) return refuse(a.owner_name, a.offer.mission, a.auction, busy_reason());
    price(a.offer, 0.5 * config_.award_window, [this, a](const Quote& q) {
      if (!can_take_work()) return refuse(a.owner_name, a.offer.mission, a.auction, busy_reason());
      if (!q.propose) return refuse(a.owner_name, a.offer.mission, a.auction, q.refusal);
      reserved_ = Job{JobKind::auctioned, a.offer, a.auction, a.owner_name, {}, false, false};
      reserved_plan_ = q.plan;
      if (!running_) set_status(proto::RobotStatus::reserved);
      else publish();
      say("I won " + a.offer.mission + "; confirming");
      delayed_send(this, after(2.0 * config_.award_window), unlock_atom::value, a.offer.mission, a.auction);
      tell(a.owner,
           proto::Confirm{a.offer.mission, a.auction, agent(), self_handle(), q.energy, q.duration, q.wait});
    });
  }

  void on_start(const proto::StartMission& s) {
    if (running_ && running_->offer.mission == s.mission && running_->auction == s.auction) return;  // repeated
    if (unacked_.count({s.mission, s.auction})) return;  // already done: the outcome is on its way
    if (!reserved_ || reserved_->offer.mission != s.mission || reserved_->auction != s.auction) {
      auto to = caf::actor_cast<proto::MissionInitiator>(current_sender());
      tell(to, proto::Failure{s.mission, s.auction, agent(), proto::FailureReason::cancelled,
                              "not reserved for it (the reservation lapsed or was dropped)"});
      return;
    }
    Job job = std::move(*reserved_);
    reserved_.reset();
    if (running_ || next_ || !queue_.empty()) {
      // Behind what it holds: it begins by begin_by or reports a timeout (see run_next).
      if (has_owner(job) && !job.repeat)
        journal({planning::WorkRecord::Kind::running, job.offer.mission, job.auction, job.owner_name});
      queue_.push_back(Queued{std::move(job), reserved_plan_, s.begin_by});
      publish();
      return;
    }
    run(std::move(job), reserved_plan_);
  }

  void on_cancel(const proto::CancelMission& c) {
    if (reserved_ && reserved_->offer.mission == c.mission && reserved_->auction == c.auction) {
      reserved_.reset();
      if (!running_) set_status(proto::RobotStatus::available);
      else publish();
      return;
    }
    for (auto it = queue_.begin(); it != queue_.end(); ++it)
      if (it->job.offer.mission == c.mission && it->job.auction == c.auction) {
        planning::WorkRecord r{planning::WorkRecord::Kind::ended, c.mission, c.auction, it->job.owner_name,
                               false, c.reason, "cancelled by its owner before it began", 0.0};
        journal(r);
        queue_.erase(it);
        publish();
        return;
      }
    if (running_ && running_->offer.mission == c.mission && running_->auction == c.auction) {
      running_->cancelled_by_owner = true;
      send(executor_, proto::AbortExecution{c.mission, c.reason, "cancelled by its owner"});
    }
  }

  void on_ack(const proto::OutcomeAck& a) {
    auto it = unacked_.find({a.mission, a.auction});
    if (it == unacked_.end()) return;
    planning::WorkRecord r = it->second.record;
    r.kind = planning::WorkRecord::Kind::acknowledged;
    journal(r);
    acknowledged_[it->first] = r;
    unacked_.erase(it);
  }

  void on_query(const proto::QueryMission& q) {
    proto::MissionState answer{q.mission, q.auction, agent(), proto::ExecutionState::unknown, {}, 0.0};
    auto done = unacked_.find({q.mission, q.auction});
    const bool queued = std::any_of(queue_.begin(), queue_.end(), [&](const Queued& x) {
      return x.job.offer.mission == q.mission && x.job.auction == q.auction;
    });
    if ((running_ && running_->offer.mission == q.mission && running_->auction == q.auction) || queued)
      answer.state = proto::ExecutionState::running;
    else if (reserved_ && reserved_->offer.mission == q.mission && reserved_->auction == q.auction)
      answer.state = proto::ExecutionState::reserved;
    else if (done != unacked_.end() || acknowledged_.count({q.mission, q.auction})) {
      const auto& r = done != unacked_.end() ? done->second.record : acknowledged_.at({q.mission, q.auction});
      answer.state = r.ok ? proto::ExecutionState::succeeded : proto::ExecutionState::failed;
      answer.reason = r.reason;
      answer.execution_time = r.execution_time;
    }
    tell(q.owner, answer);
  }

  // -- task module --

  caf::result<proto::TaskAck> on_add_task(const proto::AddTask& t) {
    if (!can_take_work()) return proto::TaskAck{t.offer.mission, false, busy_reason()};
    auto rp = make_response_promise<proto::TaskAck>();
    price(t.offer, 0.5 * config_.award_window, [this, t, rp](const Quote& q) mutable {
      if (!can_take_work() || !q.propose) {
        rp.deliver(proto::TaskAck{t.offer.mission, false, q.propose ? busy_reason() : q.refusal});
        return;
      }
      rp.deliver(proto::TaskAck{t.offer.mission, true, {}});
      Job job{JobKind::direct, t.offer, t.auction, t.owner_name, {}, false, false};
      if (running_ || next_ || !queue_.empty()) {
        journal({planning::WorkRecord::Kind::running, t.offer.mission, t.auction, t.owner_name});
        queue_.push_back(Queued{std::move(job), q.plan, now() + 2.0 * q.wait + 30.0});
        return publish();
      }
      run(std::move(job), q.plan);
    });
    return rp;
  }

  void on_emergency(const proto::AddEmergency& e) {
    say("Emergency " + e.offer.mission + " (" + e.offer.task + ") from " + e.owner_name);
    queue_first(Job{JobKind::emergency, e.offer, e.auction, e.owner_name, {}, false, false},
                proto::FailureReason::preempted, "pre-empted by emergency " + e.offer.mission);
  }

  // Runs `job` now, or as soon as the running job has stopped (which it is asked to).
  void queue_first(Job job, proto::FailureReason reason, const std::string& why) {
    if (reserved_) {
      say("Dropping my reservation of " + reserved_->offer.mission);
      reserved_.reset();
    }
    if (running_) {
      if (next_ && next_->kind != JobKind::charging && !next_->owner_name.empty())
        report(*next_, false, reason, why, 0.0);
      next_ = std::move(job);
      send(executor_, proto::AbortExecution{running_->offer.mission, reason, why});
      return;
    }
    run(std::move(job));
  }

  bool has_owner(const Job& job) const { return job.kind != JobKind::charging && !job.owner_name.empty(); }

  void run(Job job) { run(std::move(job), Planned{}, false); }
  void run(Job job, Planned plan, bool journaled = false) {
    running_ = std::move(job);
    running_plan_ = plan;
    running_since_ = now();
    running_energy_left_ = plan.energy;
    const bool charging = running_->kind == JobKind::charging;
    set_status(charging ? proto::RobotStatus::charging : proto::RobotStatus::executing);
    if (has_owner(*running_) && !running_->repeat && !journaled)
      journal({planning::WorkRecord::Kind::running, running_->offer.mission, running_->auction, running_->owner_name});
    history::Event e;
    e.kind = history::Kind::execution_began;
    e.robot = agent();
    e.mission = running_->offer.mission;
    e.auction = running_->auction;
    e.owner = has_owner(*running_) ? running_->owner_name : std::string{};
    e.name = running_->offer.task;
    trace(std::move(e));
    send(executor_, proto::ExecuteMission{running_->offer, running_->auction, snap_, charging, running_->reservation});
  }

  // -- outcomes: kept until the owner acknowledges them --

  void keep_outcome(const planning::WorkRecord& r) { unacked_[{r.mission, r.auction}] = Outcome{r, 0}; }

  void report(const Job& job, bool ok, proto::FailureReason reason, const std::string& detail, double took) {
    planning::WorkRecord r{planning::WorkRecord::Kind::ended, job.offer.mission, job.auction, job.owner_name,
                           ok, reason, detail, took};
    if (!job.repeat) journal(r);
    keep_outcome(r);
    send_outcome({r.mission, r.auction}, owner(job.owner_name));
  }

  void send_outcome(const Key& key, const proto::MissionInitiator& to) {
    auto it = unacked_.find(key);
    if (it == unacked_.end()) return;
    Outcome& o = it->second;
    const auto& r = o.record;
    if (to) {
      if (r.ok) tell(to, proto::InformDone{r.mission, r.auction, agent(), r.execution_time});
      else tell(to, proto::Failure{r.mission, r.auction, agent(), r.reason, r.detail});
    }
    delayed_send(this, after(config_.report_period), report_atom::value, r.mission, r.auction);
  }

  // Every other repetition asks the directory where the owner is now (it may have restarted).
  void report_again(const std::string& mission, std::uint32_t auction) {
    auto it = unacked_.find({mission, auction});
    if (it == unacked_.end() || muted()) {
      if (it != unacked_.end()) delayed_send(this, after(config_.report_period), report_atom::value, mission, auction);
      return;
    }
    if (++it->second.reports > config_.max_reports) {
      say("No owner acknowledged " + mission + " after " + std::to_string(config_.max_reports) + " reports; giving up");
      unacked_.erase(it);
      return;
    }
    if (it->second.reports % 2 == 0) return resolve_owner_and_report({mission, auction});
    send_outcome({mission, auction}, owner(it->second.record.owner));
  }

  void resolve_owner_and_report(const Key& key) {
    auto it = unacked_.find(key);
    if (it == unacked_.end()) return;
    const std::string name = it->second.record.owner;
    request(services().directory, after(1.0), proto::FindOwner{name})
      .then(
        [this, key, name](const std::vector<proto::OwnerEntry>& found) {
          if (!found.empty()) owners_[name] = found.front().owner;
          send_outcome(key, owner(name));
        },
        [this, key, name](const caf::error&) { send_outcome(key, owner(name)); });
  }

  // -- module reports --

  void on_progress(const proto::ExecutionProgress& p) {
    if (!running_ || running_->offer.mission != p.mission) return;
    if (running_->kind == JobKind::charging) {
      if (p.docking) send(battery_, proto::Docked{running_->reservation.request});
      return;
    }
    running_energy_left_ = p.remaining_energy;
    send(battery_, proto::MissionEnergy{p.remaining_energy});
  }

  void on_ended(const proto::ExecutionEnded& e) {
    if (!running_ || running_->offer.mission != e.mission) return;
    Job job = std::move(*running_);
    running_.reset();
    history::Event ended;
    ended.kind = history::Kind::execution_ended;
    ended.robot = agent();
    ended.mission = job.offer.mission;
    ended.auction = job.auction;
    ended.owner = has_owner(job) ? job.owner_name : std::string{};
    ended.ok = e.ok;
    ended.reason = e.ok ? std::string{} : std::string{proto::to_string(e.reason)};
    ended.detail = e.detail;
    ended.value = e.execution_time;
    trace(std::move(ended));
    if (job.kind == JobKind::charging) {
      if (!e.ok) send(battery_, proto::CancelCharge{job.reservation.request, e.detail});
    } else {
      send(battery_, proto::MissionEnergy{0.0});
      if (has_owner(job) && !job.cancelled_by_owner) report(job, e.ok, e.reason, e.detail, e.execution_time);
      if (e.ok && !job.repeat && run_context().sabotage.robot_completes_twice && !next_) {
        Job again = job;
        again.repeat = true;
        next_ = std::move(again);
      }
    }
    set_status(proto::RobotStatus::available);
    run_next();
  }

  // After a job: an emergency or the charging sequence first, then the queue in order; a queued
  // mission that can no longer begin by its bound is reported as a timeout, never run late.
  void run_next() {
    if (next_) {
      Job n = std::move(*next_);
      next_.reset();
      return run(std::move(n));
    }
    while (!queue_.empty()) {
      Queued q = std::move(queue_.front());
      queue_.pop_front();
      if (now() > q.begin_by + 1e-9) {
        report(q.job, false, proto::FailureReason::timeout, "could not begin it by " + fmt(q.begin_by) + " s", 0.0);
        continue;
      }
      return run(std::move(q.job), q.plan, true);
    }
    if (reserved_) set_status(proto::RobotStatus::reserved);
  }

  // Gives back every mission queued behind the running one (its owners offer them again).
  void return_queue(proto::FailureReason reason, const std::string& why) {
    while (!queue_.empty()) {
      Queued q = std::move(queue_.front());
      queue_.pop_front();
      report(q.job, false, reason, why, 0.0);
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
      if (!running_) set_status(proto::RobotStatus::available);
    }
    return_queue(proto::FailureReason::low_battery, "battery " + fmt(snap_.battery) + " %: going to charge first");
    if (!running_ || (running_->kind != JobKind::auctioned && running_->kind != JobKind::direct)) return;
    say("Redirecting " + running_->offer.mission + ": battery " + fmt(snap_.battery) + " %, going to charge");
    send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::low_battery,
                                          "battery " + fmt(snap_.battery) + " %: going to charge"});
  }

  void deplete() {
    say("Battery depleted: out of service");
    if (reserved_) reserved_.reset();
    next_.reset();
    return_queue(proto::FailureReason::battery_depleted, "battery at 0 %");
    if (running_) send(executor_, proto::AbortExecution{running_->offer.mission, proto::FailureReason::battery_depleted,
                                                      "battery at 0 %"});
    set_status(proto::RobotStatus::failure);
    if (snap_.airborne && config_.robot.model->can_do("emergencyLanding"))
      next_ = Job{JobKind::emergency, proto::MissionOffer{agent() + ":emergencyLanding", "emergencyLanding", {}, 600.0, {}, {}},
                  0, {}, {}, false, false};
  }

  void on_charge_needed(const proto::ChargeNeeded& n) {
    if (snap_.status == proto::RobotStatus::failure) {
      send(battery_, proto::CancelCharge{n.reservation.request, "the robot is out of service"});
      return;
    }
    proto::MissionOffer offer{n.reservation.request, "lowBattery", {{n.reservation.spot_name, n.reservation.spot_position}},
                              3600.0, {}, {}};
    Job job{JobKind::charging, std::move(offer), 0, {}, n.reservation, false, false};
    queue_first(std::move(job), proto::FailureReason::low_battery,
                "battery " + fmt(n.battery) + " % (" + n.reason + "): going to charge");
  }

  void release_handles() override {
    config_ = {};
    bidder_ = nullptr;
    executor_ = nullptr;
    battery_ = nullptr;
    reporter_ = nullptr;
    reserved_.reset();
    running_.reset();
    next_.reset();
    owners_.clear();
    unacked_.clear();
    snap_ = {};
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
  std::deque<Queued> queue_;             // confirmed and started, behind the running job
  Planned reserved_plan_, running_plan_;
  double running_since_ = 0.0;           // [s] when the running job began
  double running_energy_left_ = 0.0;     // [battery %] its latest estimate
  double bid_at_ = -1.0;                 // [s] the robot's latest proposal
  double shortage_ = 0.0;                // [%] the least work declined for the battery since the last ask
  double short_at_ = -1.0;               // [s] when it last declined for the battery
  bool shortage_pending_ = false;
  bool saving_for_scarce_ = false;       // short for a scarce mission: no other work until it charges
  std::optional<proto::MotionUpdate> last_motion_;
  std::map<std::string, proto::MissionInitiator> owners_;  // latest handle of each owner, by name
  std::map<Key, Outcome> unacked_;
  std::map<Key, planning::WorkRecord> acknowledged_;  // booked outcomes: a restored owner may ask again
  std::shared_ptr<storage::Journal> journal_;
  double muted_until_ = -1.0;
  std::set<caf::actor_addr> departed_;  // modules whose down message came before their exit message
};

} // namespace

proto::RobotPublic spawn_robot_agent(caf::actor_system& sys, Environment env, RobotAgentConfig config) {
  return spawn_counted<RobotAgent>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
