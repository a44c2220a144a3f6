#include "runtime/control_gateway.hpp"

#include "protocols/intake.hpp"

#include <caf/event_based_actor.hpp>

#include <chrono>
#include <memory>

namespace hemuro::runtime {

namespace {

// Simulated seconds in virtual time (replies come at once; only a lost actor waits this long).
constexpr auto directory_timeout = std::chrono::seconds(2);
constexpr auto owner_timeout = std::chrono::seconds(5);
constexpr auto recorder_timeout = std::chrono::seconds(30);

template <class T>
using Shared = std::shared_ptr<std::promise<T>>;

template <class T>
Shared<T> shared(std::promise<T>& p) {
  return std::make_shared<std::promise<T>>(std::move(p));
}

// Finds `owner` in the directory, then asks it `message`; `answer` gets its IntakeAnswer or why not.
template <class Message>
void ask_owner(caf::actor_system& sys, const actors::Environment& env, std::string owner, std::string mission,
               Message message, Shared<IntakeReply> answer) {
  sys.spawn([env, owner, mission, message, answer](caf::event_based_actor* self) {
    auto refuse = [answer, mission](std::string why) { answer->set_value({mission, false, std::move(why)}); };
    self->request(env.services.directory, directory_timeout, proto::FindOwner{owner})
      .then(
        [self, owner, message, answer, refuse](const std::vector<proto::OwnerEntry>& found) {
          if (found.empty()) return refuse("no mission owner named '" + owner + "' is up");
          self->request(found.front().owner, owner_timeout, message)
            .then([answer](const proto::IntakeAnswer& a) { answer->set_value({a.mission, a.accepted, a.reason}); },
                  [owner, refuse](const caf::error& e) { refuse(owner + " did not answer: " + caf::to_string(e)); });
        },
        [refuse](const caf::error& e) { refuse("the directory did not answer: " + caf::to_string(e)); });
  });
}

void list_missions(caf::actor_system& sys, const actors::Environment& env, const std::vector<std::string>& owners,
                   Shared<std::vector<OwnedMission>> answer) {
  sys.spawn([env, owners, answer](caf::event_based_actor* self) {
    auto listed = std::make_shared<std::vector<OwnedMission>>();
    auto pending = std::make_shared<std::size_t>(owners.size());
    auto one_done = [pending, listed, answer] {
      if (--*pending == 0) answer->set_value(std::move(*listed));
    };
    if (owners.empty()) return answer->set_value({});
    for (const auto& name : owners) {
      self->request(env.services.directory, directory_timeout, proto::FindOwner{name})
        .then(
          [self, name, listed, one_done](const std::vector<proto::OwnerEntry>& found) {
            if (found.empty()) return one_done();
            self->request(found.front().owner, owner_timeout, proto::ListMissions{})
              .then(
                [name, listed, one_done](const std::vector<proto::MissionEntry>& missions) {
                  for (const auto& m : missions)
                    listed->push_back({name, m.spec, m.phase, m.auction, m.executor, m.reallocations, m.end_reason});
                  one_done();
                },
                [one_done](const caf::error&) { one_done(); });
          },
          [one_done](const caf::error&) { one_done(); });
    }
  });
}

void fetch_history(caf::actor_system& sys, const actors::Environment& env, Shared<history::History> answer) {
  sys.spawn([env, answer](caf::event_based_actor* self) {
    self->request(env.services.recorder, recorder_timeout, proto::GetHistory{})
      .then([answer](const history::History& h) { answer->set_value(h); },
            [answer](const caf::error&) { answer->set_exception(std::make_exception_ptr(RunEnded{})); });
  });
}

} // namespace

void carry_requests(caf::actor_system& sys, const actors::Environment& env, const std::vector<std::string>& owners,
                    RunControl& control) {
  if (!control.has_requests()) return;
  for (auto& request : control.take_requests()) {
    if (auto* s = std::get_if<RunControl::Submit>(&request)) {
      const std::string id = s->spec.offer.mission;
      ask_owner(sys, env, s->owner, id, proto::SubmitMission{s->spec}, shared(s->answer));
    } else if (auto* w = std::get_if<RunControl::Withdraw>(&request)) {
      ask_owner(sys, env, w->owner, w->mission, proto::WithdrawMission{w->mission, w->reason}, shared(w->answer));
    } else if (auto* l = std::get_if<RunControl::ListAll>(&request)) {
      list_missions(sys, env, owners, shared(l->answer));
    } else if (auto* h = std::get_if<RunControl::FetchHistory>(&request)) {
      fetch_history(sys, env, shared(h->answer));
    }
  }
}

} // namespace hemuro::runtime
