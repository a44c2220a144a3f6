#include "actors/robot_agent.hpp"

#include "actors/supervisor.hpp"
#include "planning/robot_book.hpp"
#include "planning/work_log.hpp"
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

using timer_atom = caf::atom_constant<caf::atom("booktimer")>;

using AgentIface = proto::RobotPublic::extend_with<proto::ModuleHost>::extend<
  caf::reacts_to<timer_atom, std::uint8_t, std::string, std::uint32_t, double>>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

constexpr double forever = std::numeric_limits<double>::infinity();

namespace act = planning::robot;

planning::RobotBookSettings book_settings(const RobotAgentConfig& c, const Sabotage& sabotage) {
  return {.queue = c.queue,
          .award_window = c.award_window,
          .shortage_wait = c.shortage_wait,
          .report_period = c.report_period,
          .max_reports = c.max_reports,
          .bid = c.bid,
          .sabotage_completes_twice = sabotage.robot_completes_twice,
          .sabotage_gives_up_silently = sabotage.robot_gives_up_silently,
          .sabotage_stays_airborne = sabotage.uav_stays_airborne,
          .sabotage_ignores_reach = sabotage.uav_ignores_reach};
}

planning::RobotView view_of(const proto::RobotSnapshot& s) {
  return {.status = s.status, .position = s.position, .yaw = s.yaw, .airborne = s.airborne, .battery = s.battery,
          .charge_pending = s.charge_pending, .mission = s.mission, .accepting = s.accepting, .free_at = s.free_at,
          .time = s.time};
}

// The robot agent: the shell around the robot's book (planning/robot_book.hpp). It holds the
// handles (owners, modules), supervises the modules, journals, traces and carries out what the
// book decides; every decision about the robot's work is the book's.
class RobotAgent : public ActorBase<AgentIface> {
public:
  RobotAgent(caf::actor_config& cfg, Environment env, RobotAgentConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::agent, config.robot.name), config_(std::move(config)),
      book_({config_.robot.name, config_.robot.model, config_.robot.base, config_.robot.oracle, config_.landing_places},
            book_settings(config_, run_context().sabotage), view_of(config_.initial)) {}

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
        const double latency = uniform(config_.bid_latency_min, config_.bid_latency_max);
        carry_out(book_.on_call({c.offer, c.auction, c.owner_name, c.bid_window, c.scarce}, latency, now()));
      },
      [this](const proto::AcceptProposal& a) {
        if (muted()) return;
        owners_[a.owner_name] = a.owner;
        carry_out(book_.on_award(a.offer, a.auction, a.owner_name, now()));
      },
      [](const proto::RejectProposal&) {},
      [this](const proto::StartMission& s) {
        if (!muted()) carry_out(book_.on_start(s.mission, s.auction, s.begin_by, now()));
      },
      [this](const proto::CancelMission& c) {
        if (!muted()) carry_out(book_.on_cancel(c.mission, c.auction, c.reason, now()));
      },
      [this](const proto::OutcomeAck& a) {
        if (!muted()) carry_out(book_.on_ack(a.mission, a.auction));
      },
      [this](const proto::QueryMission& q) {
        if (muted()) return;
        owners_[q.owner_name] = q.owner;
        carry_out(book_.on_query(q.mission, q.auction, q.owner_name));
      },
      // -- task module --
      [this](const proto::AddTask& t) -> caf::result<proto::TaskAck> {
        auto rp = make_response_promise<proto::TaskAck>();
        if (muted()) return rp;  // never answered: the owner times out
        owners_[t.owner_name] = t.owner;
        const std::uint64_t token = ++task_tokens_;
        tasks_.emplace(token, rp);
        carry_out(book_.on_add_task(token, t.offer, t.auction, t.owner_name, now()));
        return rp;
      },
      [this](const proto::AddEmergency& e) {
        if (muted()) return;
        owners_[e.owner_name] = e.owner;
        carry_out(book_.on_emergency(e.offer, e.auction, e.owner_name, now()));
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
        carry_out(book_.on_charge_complete(m.request, m.full, m.reason));
      },
      // -- world --
      [this](const proto::MotionUpdate& u) {
        last_motion_ = u;
        send(battery_, u);
        carry_out(book_.on_motion(u.position, u.yaw, u.airborne, now()));
      },
      // -- fault injection --
      [this](const proto::InjectFault& f) { inject(f); },
      // -- modules --
      [this](const proto::ExecutionProgress& p) {
        carry_out(book_.on_progress(p.mission, p.remaining_energy, p.docking, now()));
      },
      [this](const proto::ExecutionEnded& e) {
        carry_out(book_.on_ended(e.mission, e.ok, e.reason, e.detail, e.execution_time, now(), e.airborne));
      },
      [this](const proto::BatteryLevel& b) { carry_out(book_.on_battery(b.level, b.charge_pending, now())); },
      [this](const proto::ChargeNeeded& n) {
        charge_accept_ = n.reservation;
        carry_out(book_.on_charge_needed({n.reservation.request, n.reservation.spot_name, n.reservation.spot_position},
                                         n.battery, n.reason, now()));
      },
      [this](const proto::ChargeFinished& f) { carry_out(book_.on_charge_finished(f.request, f.full, f.battery, now())); },
      // -- the book's timers --
      [this](timer_atom, std::uint8_t kind, const std::string& mission, std::uint32_t auction, double at) {
        const act::Timer t{static_cast<act::TimerKind>(kind), at, mission, auction};
        carry_out(muted() ? book_.postpone(t, now()) : book_.on_timer(t, now()));
      },
    };
  }

private:
  enum class Module { bidder, executor, battery, reporter };

  proto::RobotPublic self_handle() { return caf::actor_cast<proto::RobotPublic>(this); }
  proto::ModuleHost host_handle() { return caf::actor_cast<proto::ModuleHost>(this); }
  proto::RobotEntry entry() {
    return {agent(), config_.initial.category, config_.initial.model, self_handle()};
  }

  bool muted() const { return now() < muted_until_; }

  proto::RobotSnapshot snapshot_of(const planning::RobotView& v) const {
    proto::RobotSnapshot s = config_.initial;
    s.status = v.status;
    s.position = v.position;
    s.yaw = v.yaw;
    s.airborne = v.airborne;
    s.battery = v.battery;
    s.mission = v.mission;
    s.charge_pending = v.charge_pending;
    s.time = v.time;
    s.accepting = v.accepting;
    s.free_at = v.free_at;
    return s;
  }

  // -- carrying out the book's decisions --

  // This robot's event about a mission of an owner's auction.
  history::Event mission_event(history::Kind kind, const std::string& mission, std::uint32_t auction,
                               const std::string& owner) const {
    history::Event e;
    e.kind = kind;
    e.robot = agent();
    e.mission = mission;
    e.auction = auction;
    e.owner = owner;
    return e;
  }

  void carry_out(const act::Actions& actions) {
    for (const auto& action : actions) std::visit([this](const auto& a) { act(a); }, action);
  }

  void act(const act::Timer& t) {
    delayed_send(this, after(t.at - now()), timer_atom::value, static_cast<std::uint8_t>(t.kind), t.mission, t.auction,
                 t.at);
  }
  void act(const act::SendProposal& p) {
    tell(owner(p.owner), proto::Proposal{p.mission, p.auction, agent(), self_handle(), p.price, p.energy, p.duration, p.wait},
         p.delay);
  }
  void act(const act::SendRefusal& r) {
    tell(owner(r.owner),
         proto::Refusal{r.mission, r.auction, agent(), self_handle(), r.reason, r.kind == planning::RefusalKind::incapable,
                        r.kind},
         r.delay);
  }
  void act(const act::SendConfirm& c) {
    tell(owner(c.owner), proto::Confirm{c.mission, c.auction, agent(), self_handle(), c.energy, c.duration, c.wait});
  }
  void act(const act::SendDone& d) {
    tell(owner(d.owner), proto::InformDone{d.mission, d.auction, agent(), d.execution_time});
  }
  void act(const act::SendFailure& f) {
    const auto to = f.owner.empty() ? caf::actor_cast<proto::MissionInitiator>(current_sender()) : owner(f.owner);
    tell(to, proto::Failure{f.mission, f.auction, agent(), f.reason, f.detail});
  }
  void act(const act::SendState& s) {
    tell(owner(s.owner), proto::MissionState{s.mission, s.auction, agent(), static_cast<proto::ExecutionState>(s.state),
                                             s.reason, s.execution_time});
  }
  void act(const act::AnswerTask& a) {
    auto it = tasks_.find(a.token);
    if (it == tasks_.end()) return;
    it->second.deliver(proto::TaskAck{a.mission, a.accepted, a.reason});
    tasks_.erase(it);
  }
  // Asks the directory where the owner is now (it may have restarted), then reports.
  void act(const act::FindOwner& f) {
    request(services().directory, after(1.0), proto::FindOwner{f.owner})
      .then(
        [this, f](const std::vector<proto::OwnerEntry>& found) {
          if (!found.empty()) owners_[f.owner] = found.front().owner;
          carry_out(book_.report_outcome(f.mission, f.auction, now()));
        },
        [this, f](const caf::error&) { carry_out(book_.report_outcome(f.mission, f.auction, now())); });
  }
  void act(const act::Execute& e) {
    proto::ChargeAccept reservation;
    if (e.charging) {
      reservation = charge_accept_;
      reservation.request = e.ticket.request;
      reservation.spot_name = e.ticket.spot;
      reservation.spot_position = e.ticket.position;
    }
    send(executor_, proto::ExecuteMission{e.offer, e.auction, snapshot_of(e.from), e.charging, reservation});
  }
  void act(const act::Abort& a) { send(executor_, proto::AbortExecution{a.mission, a.reason, a.detail}); }
  void act(const act::ChargingDone& d) { send(executor_, proto::ChargingDone{d.request, d.full, d.reason}); }
  void act(const act::MissionEnergy& m) { send(battery_, proto::MissionEnergy{m.remaining, m.wanted}); }
  void act(const act::Docked& d) { send(battery_, proto::Docked{d.request}); }
  void act(const act::CancelCharge& c) { send(battery_, proto::CancelCharge{c.request, c.reason}); }
  void act(const act::AskBidder& a) {
    const std::uint64_t token = a.token;
    request(bidder_, after(a.bound), proto::EstimateOffer{a.offer, snapshot_of(a.from)})
      .then(
        [this, token](const proto::BidEstimate& est) {
          carry_out(book_.on_bidder(token,
                                    {true, est.propose, est.refusal, est.kind, est.energy, est.duration, est.end,
                                     est.short_of_battery},
                                    now()));
        },
        [this, token](const caf::error& err) {
          planning::BidderAnswer answer;
          answer.answered = false;
          answer.refusal = to_string(err);
          carry_out(book_.on_bidder(token, answer, now()));
        });
  }
  void act(const act::Journal& j) {
    if (journal_) journal_->append(planning::encode(j.record), j.record.must_sync());
  }
  void act(const act::Began& b) {
    auto e = mission_event(history::Kind::execution_began, b.mission, b.auction, b.owner);
    e.name = b.task;
    trace(std::move(e));
  }
  void act(const act::Ended& x) {
    auto e = mission_event(history::Kind::execution_ended, x.mission, x.auction, x.owner);
    e.ok = x.ok;
    e.reason = x.ok ? std::string{} : std::string{proto::to_string(x.reason)};
    e.detail = x.detail;
    e.value = x.took;
    trace(std::move(e));
  }
  void act(const act::StatusChanged& s) {
    auto e = mission_event(history::Kind::robot_status, s.mission, 0, {});
    e.name = std::string{proto::to_string(s.status)};
    trace(std::move(e));
  }
  void act(const act::Lapsed& l) {
    trace(mission_event(history::Kind::reservation_lapsed, l.mission, l.auction, l.owner));
  }
  void act(const act::Publish& p) { send(reporter_, snapshot_of(p.view)); }
  void act(const act::OutOfReach& o) {
    history::Event e;
    e.kind = history::Kind::out_of_reach;
    e.robot = agent();
    e.battery = o.battery;
    e.value = o.needed;
    e.detail = o.detail;
    trace(std::move(e));
  }
  void act(const act::Note& n) {
    if (n.debug) say_debug(n.text);
    else say(n.text);
  }

  proto::MissionInitiator owner(const std::string& name) const {
    auto it = owners_.find(name);
    return it == owners_.end() ? proto::MissionInitiator{} : it->second;
  }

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
                                         {config_.robot, host_handle(), self_handle(), book_.view(now()).battery,
                                          config_.battery_rule, config_.battery_check_period, config_.charge_bid_window,
                                          config_.charge_award_window, config_.charge_close_when_answered});
        link_to(battery_);
        monitor(battery_);
        if (last_motion_) send(battery_, *last_motion_);
        break;
      case Module::reporter:
        reporter_ = spawn_status_reporter(system(), e, {snapshot_of(book_.view(now())), entry(), config_.status_period});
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
      mark_failed();
      return quit(msg.reason);
    }
    say("The " + std::string{module_names[static_cast<int>(*m)]} + " crashed (" + to_string(msg.reason) +
        "); restarting it");
    spawn_module(*m);
    trace_actor(history::Kind::actor_restarted, name, {});
    if (*m == Module::executor) carry_out(book_.on_executor_restarted(to_string(msg.reason), now()));
    else if (*m == Module::battery) carry_out(book_.on_battery_restarted());
  }

  // Out of service for good: the reporter and the history hear it before the agent ends.
  void mark_failed() {
    planning::RobotView v = book_.view(now());
    const bool changed = v.status != proto::RobotStatus::failure;
    v.status = proto::RobotStatus::failure;
    send(reporter_, snapshot_of(v));
    if (changed) act(act::StatusChanged{v.status, v.mission});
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
          last_motion_ = ack.state;
          send(battery_, ack.state);
          carry_out(book_.on_attached(ack.state.position, ack.state.yaw, ack.state.airborne, ack.state.battery, now()));
        },
        [this](const caf::error& err) { say("The world did not answer: " + to_string(err)); });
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
    carry_out(book_.recover(records, now()));
  }

  void release_handles() override {
    config_ = {};
    bidder_ = nullptr;
    executor_ = nullptr;
    battery_ = nullptr;
    reporter_ = nullptr;
    owners_.clear();
    tasks_.clear();
    charge_accept_ = {};
  }

  RobotAgentConfig config_;
  planning::RobotBook book_;
  proto::BidderModule bidder_;
  proto::ExecutorModule executor_;
  proto::BatteryModule battery_;
  proto::StatusReporterModule reporter_;
  std::array<std::deque<double>, 4> restarts_;
  std::optional<proto::MotionUpdate> last_motion_;
  std::map<std::string, proto::MissionInitiator> owners_;  // latest handle of each owner, by name
  std::map<std::uint64_t, caf::typed_response_promise<proto::TaskAck>> tasks_;  // addTask answers, by token
  std::uint64_t task_tokens_ = 0;
  proto::ChargeAccept charge_accept_;    // the latest reservation the battery manager made
  std::shared_ptr<storage::Journal> journal_;
  double muted_until_ = -1.0;
  std::set<caf::actor_addr> departed_;  // modules whose down message came before their exit message
};

} // namespace

proto::RobotPublic spawn_robot_agent(caf::actor_system& sys, Environment env, RobotAgentConfig config) {
  return spawn_counted<RobotAgent>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
