#include "fakes.hpp"

#include <caf/atom.hpp>

namespace hemuro::test_support {

namespace {

double since(caf::local_actor* self, caf::actor_clock::time_point origin) {
  return std::chrono::duration<double>(self->clock().now() - origin).count();
}

caf::timespan secs(double s) { return std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(s)); }

std::string tag(const std::string& what, const std::string& mission, std::uint32_t auction) {
  return what + " " + mission + " #" + std::to_string(auction);
}

class FakeRobot : public proto::RobotPublic::base {
public:
  FakeRobot(caf::actor_config& cfg, FakeRobotScript script, proto::Directory directory,
            caf::actor_clock::time_point origin, Journal journal)
    : proto::RobotPublic::base(cfg), script_(std::move(script)), directory_(std::move(directory)), origin_(origin),
      journal_(std::move(journal)) {}

  behavior_type make_behavior() override {
    auto self_handle = caf::actor_cast<proto::RobotPublic>(this);
    request(directory_, caf::infinite, proto::RegisterRobot{{script_.name, script_.category, script_.model, self_handle}})
      .then([](bool) {});
    return {
      [this](const proto::CallForProposals& c) {
        note(tag("cfp", c.offer.mission, c.auction));
        auto me = caf::actor_cast<proto::RobotPublic>(this);
        if (script_.bids)
          delayed_send(c.owner, secs(script_.latency),
                       proto::Proposal{c.offer.mission, c.auction, script_.name, me, script_.price, 1.0, 1.0});
        else
          send(c.owner, proto::Refusal{c.offer.mission, c.auction, script_.name, me, "scripted refusal"});
      },
      [this](const proto::AcceptProposal& a) {
        note(tag("accept", a.offer.mission, a.auction));
        auto me = caf::actor_cast<proto::RobotPublic>(this);
        if (script_.on_accept == FakeRobotScript::OnAccept::confirm) {
          send(a.owner, proto::Confirm{a.offer.mission, a.auction, script_.name, me, 1.0, 1.0});
          owner_ = a.owner;
        } else if (script_.on_accept == FakeRobotScript::OnAccept::refuse) {
          send(a.owner, proto::Refusal{a.offer.mission, a.auction, script_.name, me, "scripted: busy"});
        }
      },
      [this](const proto::RejectProposal& r) { note(tag("reject", r.mission, r.auction)); },
      [this](const proto::StartMission& s) {
        note(tag("start", s.mission, s.auction));
        if (script_.on_start == FakeRobotScript::OnStart::done)
          delayed_send(owner_, secs(script_.work), proto::InformDone{s.mission, s.auction, script_.name, script_.work});
        else if (script_.on_start == FakeRobotScript::OnStart::fail)
          delayed_send(owner_, secs(script_.work),
                       proto::Failure{s.mission, s.auction, script_.name, script_.failure, "scripted failure"});
      },
      [this](const proto::CancelMission& c) { note(tag("cancel", c.mission, c.auction)); },
      [this](const proto::OutcomeAck& a) { note(tag("ack", a.mission, a.auction)); },
      [this](const proto::QueryMission& q) { note(tag("query", q.mission, q.auction)); },
      [this](const proto::AddTask& t) -> proto::TaskAck {
        note(tag("addtask", t.offer.mission, t.auction));
        return {t.offer.mission, false, "fake robots take no direct tasks"};
      },
      [this](const proto::AddEmergency& e) { note(tag("emergency", e.offer.mission, e.auction)); },
      [](const proto::ChargeBid&) {},
      [](const proto::ChargeRefusal&) {},
      [](const proto::ChargeAccept&) {},
      [](const proto::ChargeComplete&) {},
      [](const proto::MotionUpdate&) {},
      [](const proto::InjectFault&) {},
    };
  }

private:
  void note(std::string what) { journal_->push_back({since(this, origin_), std::move(what)}); }

  FakeRobotScript script_;
  proto::Directory directory_;
  caf::actor_clock::time_point origin_;
  Journal journal_;
  proto::MissionInitiator owner_;
};

class FakeOwner : public proto::MissionInitiator::base {
public:
  FakeOwner(caf::actor_config& cfg, caf::actor_clock::time_point origin, Journal journal)
    : proto::MissionInitiator::base(cfg), origin_(origin), journal_(std::move(journal)) {}

  behavior_type make_behavior() override {
    return {
      [this](const proto::Proposal& p) { note(tag("proposal", p.mission, p.auction)); },
      [this](const proto::Refusal& r) { note(tag("refusal", r.mission, r.auction) + " " + r.reason); },
      [this](const proto::Confirm& c) { note(tag("confirm", c.mission, c.auction)); },
      [this](const proto::InformDone& d) { note(tag("done", d.mission, d.auction)); },
      [this](const proto::Failure& f) {
        note(tag("failure", f.mission, f.auction) + " " + std::string{proto::to_string(f.reason)});
      },
      [this](const proto::MissionState& m) {
        static constexpr const char* states[] = {"unknown", "reserved", "running", "succeeded", "failed"};
        note(tag("state", m.mission, m.auction) + " " + states[static_cast<int>(m.state)]);
      },
    };
  }

private:
  void note(std::string what) { journal_->push_back({since(this, origin_), std::move(what)}); }
  caf::actor_clock::time_point origin_;
  Journal journal_;
};

class FakeChargingClient : public proto::ChargingClient::base {
public:
  FakeChargingClient(caf::actor_config& cfg, caf::actor_clock::time_point origin, Journal journal,
                     std::shared_ptr<proto::ChargeAccept> last_accept)
    : proto::ChargingClient::base(cfg), origin_(origin), journal_(std::move(journal)), last_accept_(std::move(last_accept)) {}

  behavior_type make_behavior() override {
    return {
      [this](const proto::ChargeBid& b) { note("bid " + b.request + " " + b.spot_name); },
      [this](const proto::ChargeRefusal& r) { note("refusal " + r.request + " " + r.reason); },
      [this](const proto::ChargeAccept& a) {
        note("accept " + a.request + " " + a.spot_name);
        *last_accept_ = a;
      },
      [this](const proto::ChargeComplete& c) { note(std::string{c.full ? "complete " : "ended "} + c.request); },
    };
  }

private:
  void note(std::string what) { journal_->push_back({since(this, origin_), std::move(what)}); }
  caf::actor_clock::time_point origin_;
  Journal journal_;
  std::shared_ptr<proto::ChargeAccept> last_accept_;
};

} // namespace

proto::RobotPublic spawn_fake_robot(caf::actor_system& sys, FakeRobotScript script, proto::Directory directory,
                                    caf::actor_clock::time_point origin, Journal journal) {
  return sys.spawn<FakeRobot>(std::move(script), std::move(directory), origin, std::move(journal));
}

proto::MissionInitiator spawn_fake_owner(caf::actor_system& sys, caf::actor_clock::time_point origin, Journal journal) {
  return sys.spawn<FakeOwner>(origin, std::move(journal));
}

proto::ChargingClient spawn_fake_charging_client(caf::actor_system& sys, caf::actor_clock::time_point origin,
                                                 Journal journal, std::shared_ptr<proto::ChargeAccept> last_accept) {
  return sys.spawn<FakeChargingClient>(origin, std::move(journal), std::move(last_accept));
}

} // namespace hemuro::test_support
