#include "actors/mission_owner.hpp"

#include "protocols/task_module.hpp"

#include <caf/atom.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace hemuro::actors {

namespace {

using announce_atom = caf::atom_constant<caf::atom("announce")>;
using close_atom = caf::atom_constant<caf::atom("close")>;
using award_atom = caf::atom_constant<caf::atom("award")>;
using watch_atom = caf::atom_constant<caf::atom("watch")>;

using OwnerIface = proto::MissionInitiator::extend<
  caf::reacts_to<announce_atom>, caf::reacts_to<close_atom, std::uint64_t>,
  caf::reacts_to<award_atom, std::string, std::uint32_t, std::uint32_t>,
  caf::reacts_to<watch_atom, std::string, std::uint32_t>>;

std::string fmt(double v, const char* f = "%.2f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string describe(const proto::MissionOffer& o) {
  std::string goals;
  for (const auto& g : o.goals) goals += (goals.empty() ? "" : " -> ") + (g.name.empty() ? std::string{"(x,y)"} : g.name);
  return o.task + (goals.empty() ? "" : ": " + goals) + ", deadline " + fmt(o.deadline, "%g") + " s";
}

bool wants(const proto::MissionOffer& o, const proto::RobotEntry& r) {
  if (!o.categories.empty() && std::find(o.categories.begin(), o.categories.end(), r.category) == o.categories.end())
    return false;
  return o.models.empty() || std::find(o.models.begin(), o.models.end(), r.model) != o.models.end();
}

class MissionOwner : public ActorBase<OwnerIface> {
public:
  MissionOwner(caf::actor_config& cfg, Environment env, OwnerConfig config)
    : ActorBase(cfg, std::move(env), ActorKind::owner, config.name), config_(std::move(config)) {}

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& down) { on_down(down); });
    for (const auto& spec : config_.missions) {
      Mission m;
      m.spec = spec;
      m.due = spec.offer_at;
      missions_.emplace(spec.offer.mission, std::move(m));
      schedule_announce(spec.offer_at);
    }
    return {
      [this](const proto::Proposal& p) { on_proposal(p); },
      [this](const proto::Refusal& r) { on_refusal(r); },
      [this](const proto::Confirm& c) { on_confirm(c); },
      [this](const proto::InformDone& d) { on_done(d); },
      [this](const proto::Failure& f) { on_failure(f); },
      [this](announce_atom) {
        scheduled_.erase(scheduled_.begin(), scheduled_.upper_bound(now() + 1e-9));
        announce_due();
      },
      [this](close_atom, std::uint64_t round) { close_round(round); },
      [this](award_atom, const std::string& id, std::uint32_t auction, std::uint32_t candidate) {
        Mission* m = find(id, auction, Phase::awarding);
        if (!m || m->direct || m->candidate != candidate) return;
        say(id + ": no confirmation from " + m->candidates[candidate].bidder + " within " +
            fmt(config_.auction.award_window, "%g") + " s");
        ++m->candidate;
        award_next(*m);
      },
      [this](watch_atom, const std::string& id, std::uint32_t auction) {
        Mission* m = find(id, auction, Phase::executing);
        if (!m) return;
        say(id + ": no report from " + m->executor + " past its deadline; withdrawing it");
        send(m->executor_handle, proto::CancelMission{id, auction, proto::FailureReason::owner_timeout});
        reallocate(*m, proto::FailureReason::owner_timeout, "watchdog");
      },
    };
  }

private:
  enum class Phase { waiting, announced, awarding, executing, completed, failed };

  struct Mission {
    OwnedMission spec;
    Phase phase = Phase::waiting;
    double due = 0.0;
    std::uint32_t auction = 0;
    double first_offered = -1.0;     // [s]
    int reallocations = 0;
    bool direct = false;             // the current attempt is addTask / addEmergency
    bool assign_tried = false;       // the direct robot declined once: auction from now on
    std::uint64_t round = 0;
    std::vector<planning::Bid> bids;
    std::map<std::string, proto::MissionParticipant> bidders;
    std::vector<planning::Bid> candidates;
    std::uint32_t candidate = 0;
    std::string executor;
    proto::MissionParticipant executor_handle;
  };

  proto::MissionInitiator self_handle() { return caf::actor_cast<proto::MissionInitiator>(this); }

  Mission* find(const std::string& id, std::uint32_t auction, Phase phase) {
    auto it = missions_.find(id);
    if (it == missions_.end() || it->second.auction != auction || it->second.phase != phase) return nullptr;
    return &it->second;
  }

  void event(const Mission& m, proto::MissionEventKind kind, proto::FailureReason reason = proto::FailureReason::failure,
             std::string detail = {}, double estimated = 0.0, double execution_time = 0.0) {
    send(services().logger,
         proto::MissionEvent{m.spec.offer.mission, kind, m.auction, m.spec.offer.task, agent(), m.executor,
                             m.spec.offer.deadline, estimated, execution_time, reason, std::move(detail)});
  }

  void schedule_announce(double at) {
    const double t = std::max(at, now());
    if (scheduled_.count(t)) return;
    scheduled_.insert(t);
    delayed_send(this, after(t - now()), announce_atom::value);
  }

  bool expired(const Mission& m) const { return m.spec.expires_at > 0 && now() >= m.spec.expires_at; }

  void announce_due() {
    std::vector<Mission*> round;
    for (auto& [id, m] : missions_) {
      if (m.phase != Phase::waiting || m.due > now() + 1e-9) continue;
      if (expired(m)) {
        give_up(m, proto::FailureReason::timeout, "past its expiry at " + fmt(m.spec.expires_at, "%g") + " s");
        continue;
      }
      if (!m.spec.assign.empty() && !m.assign_tried) assign_directly(m);
      else round.push_back(&m);
    }
    if (round.empty()) return;
    const std::uint64_t round_id = ++rounds_;
    std::vector<std::string> ids;
    for (Mission* m : round) {
      ++m->auction;
      if (m->first_offered < 0) m->first_offered = now();
      m->phase = Phase::announced;
      m->round = round_id;
      m->direct = false;
      m->bids.clear();
      m->bidders.clear();
      m->candidates.clear();
      m->candidate = 0;
      m->executor.clear();
      ids.push_back(m->spec.offer.mission);
    }
    request(services().directory, after(config_.auction.bid_window), proto::FindRobots{})
      .then(
        [this, ids, round_id](const std::vector<proto::RobotEntry>& robots) {
          for (const auto& id : ids) {
            Mission& m = missions_.at(id);
            if (m.phase != Phase::announced || m.round != round_id) continue;
            event(m, proto::MissionEventKind::offered);
            const proto::CallForProposals cfp{m.spec.offer, m.auction, agent(), self_handle(),
                                              config_.auction.bid_window};
            std::size_t n = 0;
            for (const auto& r : robots)
              if (wants(m.spec.offer, r)) {
                send(r.robot, cfp);
                ++n;
              }
            say("Offering mission " + id + " (" + describe(m.spec.offer) + ") to " + std::to_string(n) + " robot" +
                (n == 1 ? "" : "s") + (m.auction > 1 ? ", auction " + std::to_string(m.auction) : ""));
          }
          delayed_send(this, after(config_.auction.bid_window), close_atom::value, round_id);
        },
        [this, ids, round_id](const caf::error& err) {
          say("The directory did not answer (" + to_string(err) + "); offering again later");
          for (const auto& id : ids) {
            Mission& m = missions_.at(id);
            if (m.phase == Phase::announced && m.round == round_id) wait_and_reoffer(m);
          }
        });
  }

  void wait_and_reoffer(Mission& m) {
    m.phase = Phase::waiting;
    m.due = now() + config_.auction.reoffer_interval;
    schedule_announce(m.due);
  }

  void close_round(std::uint64_t round_id) {
    planning::AuctionRound round;
    std::vector<Mission*> members;
    for (auto& [id, m] : missions_) {
      if (m.phase != Phase::announced || m.round != round_id) continue;
      members.push_back(&m);
      round.missions.push_back(id);
      round.waiting[id] = now() - m.first_offered;
      round.bids.insert(round.bids.end(), m.bids.begin(), m.bids.end());
    }
    if (members.empty()) return;
    const planning::Ranking ranking = config_.allocator->rank(round);
    for (Mission* m : members) {
      m->candidates = ranking.at(m->spec.offer.mission);
      m->candidate = 0;
      if (m->candidates.empty()) {
        say("No bids for mission " + m->spec.offer.mission + "; offering it again in " +
            fmt(config_.auction.reoffer_interval, "%g") + " s");
        wait_and_reoffer(*m);
        continue;
      }
      m->phase = Phase::awarding;
      award_next(*m);
    }
  }

  void award_next(Mission& m) {
    if (m.candidate >= m.candidates.size()) {
      say("No bidder left for mission " + m.spec.offer.mission + "; offering it again in " +
          fmt(config_.auction.reoffer_interval, "%g") + " s");
      wait_and_reoffer(m);
      return;
    }
    const planning::Bid& bid = m.candidates[m.candidate];
    say("Mission " + m.spec.offer.mission + ": " + std::to_string(m.bids.size()) + " bid" +
        (m.bids.size() == 1 ? "" : "s") + "; awarding " + bid.bidder + " (price " + fmt(bid.price, "%.4f") + ")");
    send(m.bidders.at(bid.bidder), proto::AcceptProposal{m.spec.offer, m.auction, agent(), self_handle()});
    delayed_send(this, after(config_.auction.award_window), award_atom::value, m.spec.offer.mission, m.auction,
                 m.candidate);
  }

  void on_proposal(const proto::Proposal& p) {
    Mission* m = find(p.mission, p.auction, Phase::announced);
    if (!m) {
      send(p.bidder, proto::RejectProposal{p.mission, p.auction});
      return;
    }
    m->bids.push_back(planning::Bid{p.mission, p.bidder_name, p.price, p.energy, p.duration, arrivals_++});
    m->bidders[p.bidder_name] = p.bidder;
  }

  void on_refusal(const proto::Refusal& r) {
    Mission* m = find(r.mission, r.auction, Phase::awarding);
    if (!m || m->direct || m->candidates[m->candidate].bidder != r.bidder_name) return;
    say(r.mission + ": " + r.bidder_name + " declined the award (" + r.reason + ")");
    ++m->candidate;
    award_next(*m);
  }

  void on_confirm(const proto::Confirm& c) {
    Mission* m = find(c.mission, c.auction, Phase::awarding);
    if (!m || m->direct || m->candidates[m->candidate].bidder != c.executor_name) {
      send(c.executor, proto::CancelMission{c.mission, c.auction, proto::FailureReason::cancelled});
      return;
    }
    for (const auto& [name, handle] : m->bidders)
      if (name != c.executor_name) send(handle, proto::RejectProposal{c.mission, c.auction});
    start(*m, c.executor_name, c.executor, c.duration);
    send(c.executor, proto::StartMission{c.mission, c.auction});
  }

  void start(Mission& m, const std::string& name, const proto::MissionParticipant& handle, double estimated) {
    m.phase = Phase::executing;
    m.executor = name;
    m.executor_handle = handle;
    monitor(handle);
    event(m, proto::MissionEventKind::allocated, proto::FailureReason::failure, {}, estimated);
    event(m, proto::MissionEventKind::started);
    say("Mission " + m.spec.offer.mission + " starts on " + name +
        (estimated > 0 ? " (estimated " + fmt(estimated, "%.1f") + " s)" : ""));
    delayed_send(this, after(m.spec.offer.deadline + config_.auction.watchdog_grace), watch_atom::value,
                 m.spec.offer.mission, m.auction);
  }

  void assign_directly(Mission& m) {
    ++m.auction;
    m.phase = Phase::awarding;
    m.direct = true;
    m.executor.clear();
    event(m, proto::MissionEventKind::offered);
    const std::string id = m.spec.offer.mission;
    const std::uint32_t auction = m.auction;
    auto fall_back = [this, id, auction](const std::string& why) {
      Mission* mm = find(id, auction, Phase::awarding);
      if (!mm) return;
      say(id + ": " + mm->spec.assign + " cannot take it (" + why + "); auctioning it instead");
      mm->assign_tried = true;
      mm->phase = Phase::waiting;
      mm->due = now();
      schedule_announce(now());
    };
    request(services().directory, after(config_.auction.award_window), proto::FindRobots{})
      .then(
        [this, id, auction, fall_back](const std::vector<proto::RobotEntry>& robots) {
          Mission* mm = find(id, auction, Phase::awarding);
          if (!mm) return;
          auto r = std::find_if(robots.begin(), robots.end(),
                                [&](const proto::RobotEntry& e) { return e.name == mm->spec.assign; });
          if (r == robots.end()) return fall_back("not in the directory");
          const proto::RobotEntry robot = *r;
          if (mm->spec.emergency) {
            say("Emergency " + id + " (" + describe(mm->spec.offer) + ") sent to " + robot.name);
            send(robot.robot, proto::AddEmergency{mm->spec.offer, auction, agent(), self_handle()});
            start(*mm, robot.name, robot.robot, 0.0);
            return;
          }
          say("Assigning mission " + id + " (" + describe(mm->spec.offer) + ") to " + robot.name);
          const proto::TaskModule tm = robot.robot;
          request(tm, after(config_.auction.award_window), proto::AddTask{mm->spec.offer, auction, agent(), self_handle()})
            .then(
              [this, id, auction, robot, fall_back](const proto::TaskAck& ack) {
                Mission* m3 = find(id, auction, Phase::awarding);
                if (!m3) return;
                if (!ack.accepted) return fall_back(ack.reason);
                start(*m3, robot.name, robot.robot, 0.0);
              },
              [fall_back](const caf::error& err) { fall_back(to_string(err)); });
        },
        [fall_back](const caf::error& err) { fall_back("directory: " + to_string(err)); });
  }

  void on_done(const proto::InformDone& d) {
    Mission* m = find(d.mission, d.auction, Phase::executing);
    if (!m) return;
    m->phase = Phase::completed;
    demonitor(m->executor_handle.address());
    event(*m, proto::MissionEventKind::completed, proto::FailureReason::failure, {}, 0.0, d.execution_time);
    say("Mission " + d.mission + " completed by " + d.executor_name + " in " + fmt(d.execution_time, "%.1f") + " s");
  }

  void on_failure(const proto::Failure& f) {
    Mission* m = find(f.mission, f.auction, Phase::executing);
    if (!m) return;
    say("Mission " + f.mission + ": " + f.executor_name + " reports " + std::string{proto::to_string(f.reason)} +
        (f.detail.empty() ? "" : " (" + f.detail + ")"));
    reallocate(*m, f.reason, f.detail);
  }

  void on_down(const caf::down_msg& down) {
    for (auto& [id, m] : missions_) {
      if (m.phase != Phase::executing || m.executor_handle.address() != down.source) continue;
      say("Mission " + id + ": its executor " + m.executor + " went down");
      reallocate(m, proto::FailureReason::executor_lost, to_string(down.reason));
    }
  }

  void reallocate(Mission& m, proto::FailureReason reason, const std::string& detail) {
    demonitor(m.executor_handle.address());
    ++m.reallocations;
    event(m, proto::MissionEventKind::reallocated, reason, detail);
    if (m.reallocations > config_.auction.max_reallocations)
      return give_up(m, reason, "more than " + std::to_string(config_.auction.max_reallocations) + " reallocations");
    if (expired(m)) return give_up(m, reason, "past its expiry");
    say("Offering mission " + m.spec.offer.mission + " again (reallocation " + std::to_string(m.reallocations) + ")");
    m.phase = Phase::waiting;
    m.due = now();
    schedule_announce(now());
  }

  void give_up(Mission& m, proto::FailureReason reason, const std::string& why) {
    m.phase = Phase::failed;
    event(m, proto::MissionEventKind::failed, reason, why);
    say("Mission " + m.spec.offer.mission + " failed: " + why);
  }

  OwnerConfig config_;
  std::map<std::string, Mission> missions_;
  std::set<double> scheduled_;
  std::uint64_t arrivals_ = 0;
  std::uint64_t rounds_ = 0;
};

} // namespace

proto::MissionInitiator spawn_mission_owner(caf::actor_system& sys, Environment env, OwnerConfig config) {
  return spawn_counted<MissionOwner>(sys, std::move(env), std::move(config));
}

} // namespace hemuro::actors
