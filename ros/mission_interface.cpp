#include "ros/mission_interface.hpp"

#include "web/page_requests.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <future>
#include <map>
#include <optional>
#include <thread>
#include <variant>

namespace hemuro::ros_bridge {

namespace {

using nlohmann::json;
using wall_clock = std::chrono::steady_clock;

// A request on its way to an owner. One refused because its owner is not up (the run's first
// moments, an owner restarting) is asked again until `retry_until`.
struct PendingAnswer {
  std::string request;  // add | cancel
  std::string owner;
  planning::MissionSpec spec;  // add
  std::string mission;         // cancel
  wall_clock::time_point retry_until;
  std::future<runtime::IntakeReply> reply;
};

constexpr auto owner_retry = std::chrono::seconds(5);
const std::string withdraw_reason = "cancelled through the ROS interface";

bool owner_not_up(const runtime::IntakeReply& r) {
  return !r.accepted && r.reason.rfind("no mission owner named", 0) == 0 && r.reason.find("is up") != std::string::npos;
}

template <class T>
bool ready(const std::future<T>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

std::string answer_json(const std::string& request, const std::string& mission, bool accepted, const std::string& reason) {
  return json{{"request", request}, {"mission", mission}, {"accepted", accepted}, {"reason", reason}}.dump();
}

// The id a client gave ("id"), checked, or none.
std::variant<std::optional<std::string>, web::BadRequest> client_id(const std::string& payload) {
  const json j = json::parse(payload, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("id")) return std::optional<std::string>{};
  const json& id = j.at("id");
  if (!id.is_string() || id.get_ref<const std::string&>().empty() || id.get_ref<const std::string&>().size() > 64)
    return web::BadRequest{"'id' must be a non-empty string of at most 64 characters"};
  return std::optional<std::string>{id.get<std::string>()};
}

} // namespace

MissionInterface::MissionInterface(std::unique_ptr<MissionChannel> channel, web::Scene scene,
                                   std::shared_ptr<runtime::RunControl> control, MissionInterfaceOptions options)
  : channel_(std::move(channel)), scene_(std::move(scene)), control_(std::move(control)), options_(options),
    thread_([this] { loop(); }) {}

MissionInterface::~MissionInterface() {
  stop_.store(true);
  thread_.join();
}

void MissionInterface::loop() {
  std::vector<PendingAnswer> pending;
  std::future<std::vector<runtime::OwnedMission>> missions;
  std::future<history::History> history;
  std::size_t next_id = 1;
  auto next_status = wall_clock::now();
  const auto poll = std::chrono::duration<double>(options_.poll_period);
  const auto status = std::chrono::duration_cast<wall_clock::duration>(std::chrono::duration<double>(options_.status_period));
  while (!stop_.load()) {
    for (auto& request : channel_->poll()) {
      if (request.kind == MissionRequest::Kind::add) {
        auto parsed = web::parse_add_mission(request.payload, scene_);
        auto id = client_id(request.payload);
        if (auto* bad = std::get_if<web::BadRequest>(&parsed)) {
          channel_->publish_answer(answer_json("add", "", false, bad->message));
        } else if (auto* bad_id = std::get_if<web::BadRequest>(&id)) {
          channel_->publish_answer(answer_json("add", "", false, bad_id->message));
        } else {
          auto& add = std::get<web::AddMission>(parsed);
          const auto& given = std::get<std::optional<std::string>>(id);
          add.spec.offer.mission = given ? *given : "R" + std::to_string(next_id++);
          auto reply = control_->submit(add.owner, add.spec);
          pending.push_back({"add", add.owner, add.spec, {}, wall_clock::now() + owner_retry, std::move(reply)});
        }
      } else {
        auto parsed = web::parse_cancel_mission(request.payload, scene_);
        if (auto* bad = std::get_if<web::BadRequest>(&parsed)) {
          channel_->publish_answer(answer_json("cancel", "", false, bad->message));
        } else {
          const auto& c = std::get<web::CancelMission>(parsed);
          pending.push_back({"cancel", c.owner, {}, c.mission, wall_clock::now() + owner_retry,
                             control_->withdraw(c.owner, c.mission, withdraw_reason)});
        }
      }
    }
    for (auto it = pending.begin(); it != pending.end();) {
      if (!ready(it->reply)) {
        ++it;
        continue;
      }
      try {
        const auto r = it->reply.get();
        if (owner_not_up(r) && wall_clock::now() < it->retry_until) {
          it->reply = it->request == "add" ? control_->submit(it->owner, it->spec)
                                           : control_->withdraw(it->owner, it->mission, withdraw_reason);
          ++it;
          continue;
        }
        channel_->publish_answer(answer_json(it->request, r.mission, r.accepted, r.reason));
      } catch (const std::exception& e) {
        channel_->publish_answer(answer_json(it->request, "", false, e.what()));
      }
      it = pending.erase(it);
    }
    if (!control_->ended() && wall_clock::now() >= next_status) {
      next_status += status;
      if (!missions.valid()) missions = control_->missions();
      if (!history.valid()) history = control_->history();
    }
    try {
      if (ready(missions)) channel_->publish_missions(missions_json(missions.get()));
      if (ready(history)) channel_->publish_agents(agents_json(history.get(), scene_));
    } catch (const runtime::RunEnded&) {
    }
    std::this_thread::sleep_for(poll);
  }
}

std::string missions_json(const std::vector<runtime::OwnedMission>& missions) {
  json out = json::array();
  for (const auto& m : missions)
    out.push_back({{"owner", m.owner},
                   {"mission", m.spec.offer.mission},
                   {"task", m.spec.offer.task},
                   {"phase", m.phase},
                   {"executor", m.executor},
                   {"auction", m.auction},
                   {"reallocations", m.reallocations},
                   {"end_reason", m.end_reason}});
  return out.dump();
}

std::string agents_json(const history::History& history, const web::Scene& scene) {
  struct Agent {
    const history::Event* sample = nullptr;
    std::string mission;
  };
  std::map<std::string, Agent> agents;
  for (const auto& r : scene.robots) agents[r.name];
  for (const auto& e : history) {
    auto it = agents.find(e.robot);
    if (it == agents.end()) continue;
    if (e.kind == history::Kind::robot_sample) it->second.sample = &e;
    else if (e.kind == history::Kind::execution_began) it->second.mission = e.mission;
    else if (e.kind == history::Kind::execution_ended && it->second.mission == e.mission) it->second.mission.clear();
  }
  json out = json::array();
  for (const auto& r : scene.robots) {
    const Agent& a = agents[r.name];
    json j{{"robot", r.name}, {"model", r.model}, {"mission", a.mission}};
    if (a.sample) {
      j["x"] = a.sample->position.x;
      j["y"] = a.sample->position.y;
      j["yaw"] = a.sample->yaw;
      j["battery"] = a.sample->battery;
      j["time"] = a.sample->time;
    }
    out.push_back(std::move(j));
  }
  return out.dump();
}

} // namespace hemuro::ros_bridge
