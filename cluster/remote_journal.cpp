#include "cluster/remote_journal.hpp"

#include <caf/scoped_actor.hpp>

#include <map>
#include <mutex>

namespace hemuro::cluster {

namespace {

class RemoteJournal final : public storage::Journal {
public:
  RemoteJournal(caf::actor_system& sys, proto::NodeHub hub, std::string name, RemoteJournalOptions options)
    : sys_(sys), hub_(std::move(hub)), name_(std::move(name)), options_(options) {}

  void append(std::string_view record, bool sync) override {
    std::lock_guard lock{mutex_};
    ask(proto::JournalAppend{options_.lease, name_, std::string{record}, sync});
  }

  std::vector<std::string> read() override { return recover().records; }

  storage::JournalRecovery recover() override {
    std::lock_guard lock{mutex_};
    proto::JournalAnswer a = ask(proto::JournalRead{options_.lease, name_});
    torn_ = a.torn;
    storage::JournalRecovery r;
    r.records = std::move(a.records);
    r.torn_bytes = a.torn;
    for (std::size_t i = 0; i + 4 < a.damage.size() && i / 5 < a.damage_what.size(); i += 5)
      r.damage.push_back({static_cast<std::size_t>(a.damage[i]), a.damage[i + 1], a.damage[i + 2], a.damage[i + 3],
                          a.damage[i + 4], a.damage_what[i / 5]});
    r.kept_aside = a.kept_aside;
    return r;
  }

  std::size_t torn() const override { return torn_; }

private:
  template <class Request>
  proto::JournalAnswer ask(Request request) {
    caf::scoped_actor self{sys_};
    proto::JournalAnswer answer;
    std::string failed;
    self->request(hub_, options_.timeout, std::move(request))
      .receive([&](proto::JournalAnswer& a) { answer = std::move(a); },
               [&](const caf::error& e) { failed = "the world node did not answer: " + sys_.render(e); });
    if (failed.empty() && !answer.refused.empty()) failed = "the world node refused it: " + answer.refused;
    if (answer.unreadable) throw storage::JournalHeaderError("journal " + name_ + " (kept on the world node): " + failed);
    if (!failed.empty()) throw storage::JournalError("journal " + name_ + " (kept on the world node): " + failed);
    return answer;
  }

  caf::actor_system& sys_;
  proto::NodeHub hub_;
  std::string name_;
  RemoteJournalOptions options_;
  std::mutex mutex_;
  std::size_t torn_ = 0;
};

class RemoteStore final : public storage::JournalStore {
public:
  RemoteStore(caf::actor_system& sys, proto::NodeHub hub, RemoteJournalOptions options)
    : sys_(sys), hub_(std::move(hub)), options_(options) {}

  std::shared_ptr<storage::Journal> open(const std::string& name) override {
    std::lock_guard lock{mutex_};
    auto& j = journals_[name];
    if (!j) j = std::make_shared<RemoteJournal>(sys_, hub_, name, options_);
    return j;
  }

private:
  caf::actor_system& sys_;
  proto::NodeHub hub_;
  RemoteJournalOptions options_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<storage::Journal>> journals_;
};

} // namespace

std::shared_ptr<storage::JournalStore> remote_journals(caf::actor_system& sys, proto::NodeHub hub,
                                                       RemoteJournalOptions options) {
  return std::make_shared<RemoteStore>(sys, std::move(hub), options);
}

} // namespace hemuro::cluster
