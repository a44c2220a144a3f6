#include "actors/directory.hpp"

#include "planning/candidate_index.hpp"
#include "planning/mission.hpp"

#include <algorithm>
#include <map>

namespace hemuro::actors {

namespace {

using DirectoryIface = proto::Directory::extend_with<proto::FaultTarget>;

class DirectoryActor : public ActorBase<DirectoryIface> {
public:
  DirectoryActor(caf::actor_config& cfg, Environment env)
    : ActorBase(cfg, std::move(env), ActorKind::directory, "Directory") {}

  behavior_type make_behavior() override {
    set_down_handler([this](const caf::down_msg& down) { on_down(down); });
    return {
      [](const proto::InjectFault& f) { crash(f); },
      [this](const proto::RegisterRobot& r) -> bool { return add_robot(r.entry); },
      [this](const proto::RegisterStation& r) -> bool {
        const auto& e = r.entry;
        if (auto it = stations_.find(e.name); it != stations_.end()) {
          if (it->second.station == e.station) return true;  // a refresh
          if (it->second.station) return false;
        }
        if (robots_.count(e.name)) return false;
        stations_[e.name] = e;
        monitor(e.station);
        return true;
      },
      [this](const proto::RegisterOwner& r) -> bool {
        const auto& e = r.entry;
        if (auto it = owners_.find(e.name); it != owners_.end()) {
          if (it->second.owner == e.owner) return true;
          demonitor(it->second.owner.address());  // a restarted owner takes over its name
        }
        owners_[e.name] = e;
        monitor(e.owner);
        return true;
      },
      [this](const proto::AgentStatus& s) {
        auto it = robots_.find(s.name);
        if (it == robots_.end() && s.entry.robot && add_robot(s.entry)) it = robots_.find(s.name);
        if (it != robots_.end() && it->second.entry.robot == s.entry.robot) {
          it->second.status = s;
          index(it->second);
        }
      },
      [this](const proto::FindCandidates& q) {
        std::vector<proto::CandidateList> out;
        out.reserve(q.queries.size());
        for (const auto& c : q.queries) {
          const planning::CandidateQuery query{c.near, c.categories, c.models, c.k, now()};
          // Robots that went down count as capable: they may come back (a mission nobody can do is one that
          // every robot of the fleet refused for good).
          const auto capable = index_.capable(query) + departed_capable(c.categories, c.models);
          proto::CandidateList list{c.mission, {}, static_cast<std::uint32_t>(capable)};
          for (const auto& name : index_.candidates(query)) list.robots.push_back(robots_.at(name).entry);
          out.push_back(std::move(list));
        }
        return out;
      },
      [this](const proto::FindRobots& q) {
        std::vector<proto::RobotEntry> out;
        for (const auto& [name, r] : robots_) {
          if (r.status.status == proto::RobotStatus::failure) continue;
          if (!q.categories.empty() &&
              std::find(q.categories.begin(), q.categories.end(), r.entry.category) == q.categories.end())
            continue;
          out.push_back(r.entry);
        }
        return out;
      },
      [this](const proto::FindStations&) {
        std::vector<proto::StationEntry> out;
        for (const auto& [name, s] : stations_) out.push_back(s);
        return out;
      },
      [this](const proto::FindOwner& q) {
        std::vector<proto::OwnerEntry> out;
        if (auto it = owners_.find(q.name); it != owners_.end()) out.push_back(it->second);
        return out;
      },
      [this](const proto::DirectorySnapshot&) {
        std::vector<proto::AgentStatus> out;
        for (const auto& [name, r] : robots_) out.push_back(r.status);
        return out;
      },
      [this](const proto::LastStatus& q) {
        std::vector<proto::AgentStatus> out;
        if (auto it = robots_.find(q.name); it != robots_.end()) out.push_back(it->second.status);
        else if (auto d = departed_.find(q.name); d != departed_.end()) out.push_back(d->second);
        return out;
      },
    };
  }

private:
  struct Robot {
    proto::RobotEntry entry;
    proto::AgentStatus status;
  };

  bool add_robot(const proto::RobotEntry& e) {
    if (auto it = robots_.find(e.name); it != robots_.end()) return it->second.entry.robot == e.robot;
    if (stations_.count(e.name)) return false;
    auto& r = robots_[e.name] = Robot{e, proto::AgentStatus{e.name, proto::RobotStatus::available, {}, 0, 0, "", now(), e}};
    index(r);
    departed_.erase(e.name);
    monitor(e.robot);
    return true;
  }

  void index(const Robot& r) {
    const auto& s = r.status;
    index_.upsert({r.entry.name, r.entry.category, r.entry.model, s.position, s.status != proto::RobotStatus::failure,
                   s.accepting && s.status != proto::RobotStatus::failure, s.free_at});
  }

  std::size_t departed_capable(const std::vector<planning::Category>& categories,
                               const std::vector<std::string>& models) const {
    std::size_t n = 0;
    for (const auto& [name, last] : departed_)
      if (planning::offer_admits({{}, {}, {}, 0.0, categories, models}, {name, last.entry.category, last.entry.model})) ++n;
    return n;
  }

  void on_down(const caf::down_msg& down) {
    for (auto it = robots_.begin(); it != robots_.end(); ++it)
      if (it->second.entry.robot.address() == down.source) {
        say("Robot " + it->first + " went down; removed from the directory");
        departed_[it->first] = it->second.status;
        index_.erase(it->first);
        robots_.erase(it);
        return;
      }
    for (auto it = stations_.begin(); it != stations_.end(); ++it)
      if (it->second.station.address() == down.source) {
        say("Station " + it->first + " went down; removed from the directory");
        stations_.erase(it);
        return;
      }
    for (auto it = owners_.begin(); it != owners_.end(); ++it)
      if (it->second.owner.address() == down.source) {
        owners_.erase(it);
        return;
      }
  }

  void release_handles() override {
    robots_.clear();
    stations_.clear();
    owners_.clear();
    departed_.clear();
  }

  std::map<std::string, Robot> robots_;
  planning::CandidateIndex index_;   // where the robots are and whether they take work, for FindCandidates
  std::map<std::string, proto::StationEntry> stations_;
  std::map<std::string, proto::OwnerEntry> owners_;
  std::map<std::string, proto::AgentStatus> departed_;  // last word of robots that went down
};

} // namespace

proto::Directory spawn_directory(caf::actor_system& sys, Environment env) {
  return caf::actor_cast<proto::Directory>(spawn_counted<DirectoryActor>(sys, std::move(env)));
}

} // namespace hemuro::actors
