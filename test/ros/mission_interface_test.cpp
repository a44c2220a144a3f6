// hemuro's ROS interface over a scripted channel (no ROS needed): requests from the middleware
// become missions through the run's control and the owners' intake, bad ones are answered with the
// reason, and mission and agent status are published during a real-time run of the empty scenario.

#include "ros/mission_interface.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <mutex>

namespace hemuro::ros_bridge {
namespace {

using nlohmann::json;

// A sanitizer build runs 5-15 times slower: the wall clock it keeps pace with goes slower too.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr double build_slowdown = 10.0;
#else
constexpr double build_slowdown = 1.0;
#endif

struct Published {
  std::mutex mutex;
  std::vector<MissionRequest> inbox;
  std::vector<json> answers, missions, agents;
};

class ScriptedChannel final : public MissionChannel {
public:
  explicit ScriptedChannel(Published& p) : p_(p) {}
  std::vector<MissionRequest> poll() override {
    std::lock_guard lock(p_.mutex);
    return std::exchange(p_.inbox, {});
  }
  void publish_answer(const std::string& s) override { keep(p_.answers, s); }
  void publish_missions(const std::string& s) override { keep(p_.missions, s); }
  void publish_agents(const std::string& s) override { keep(p_.agents, s); }

private:
  void keep(std::vector<json>& where, const std::string& s) {
    std::lock_guard lock(p_.mutex);
    where.push_back(json::parse(s));
  }
  Published& p_;
};

const json* answer_for(const std::vector<json>& answers, const std::string& request, const std::string& mission) {
  for (const auto& a : answers)
    if (a["request"] == request && a["mission"] == mission) return &a;
  return nullptr;
}

TEST(MissionInterface, RequestsBecomeMissionsAndStatusIsPublished) {
  const auto run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty.yaml");
  Published p;
  p.inbox = {
    {MissionRequest::Kind::add, R"({"task": "inspectPlace", "goals": ["BigRoom03"], "deadline": 50, "owner": "CStation1", "id": "extra"})"},
    {MissionRequest::Kind::add, R"({"task": "measureTemperature", "goals": ["Room03"], "deadline": 80, "owner": "CStation1"})"},
    {MissionRequest::Kind::add, "not json"},
    {MissionRequest::Kind::add, R"({"task": "fly", "goals": ["Room01"], "deadline": 50, "owner": "CStation1"})"},
    {MissionRequest::Kind::cancel, R"({"owner": "CStation1", "mission": "ghost"})"},
  };
  runtime::RunOptions options;
  options.realtime = 50 / build_slowdown;
  options.journal_sync = false;
  options.control = std::make_shared<runtime::RunControl>(false);
  runtime::RunResult result;
  {
    MissionInterface interface(std::make_unique<ScriptedChannel>(p), web::scene_of(run.scenario, *run.world),
                               options.control, {/*poll_period*/ 0.01, /*status_period*/ 0.05});
    result = runtime::run_scenario(run, options);
  }
  EXPECT_EQ(result.summary.missions_completed, 6u);
  const auto completed = [&](const std::string& id) {
    return std::any_of(result.missions.begin(), result.missions.end(),
                       [&](const auto& r) { return r.id == id && r.status == "Complete"; });
  };
  EXPECT_TRUE(completed("extra"));
  EXPECT_TRUE(completed("R1"));

  std::lock_guard lock(p.mutex);
  ASSERT_TRUE(answer_for(p.answers, "add", "extra"));
  EXPECT_TRUE((*answer_for(p.answers, "add", "extra"))["accepted"].get<bool>());
  ASSERT_TRUE(answer_for(p.answers, "add", "R1"));
  ASSERT_TRUE(answer_for(p.answers, "cancel", "ghost"));
  EXPECT_FALSE((*answer_for(p.answers, "cancel", "ghost"))["accepted"].get<bool>());
  const auto refused = std::count_if(p.answers.begin(), p.answers.end(), [](const json& a) {
    return a["request"] == "add" && !a["accepted"].get<bool>() && !a["reason"].get<std::string>().empty();
  });
  EXPECT_EQ(refused, 2);  // not JSON; a task no robot can do

  ASSERT_FALSE(p.missions.empty());
  const bool listed = std::any_of(p.missions.begin(), p.missions.end(), [](const json& doc) {
    return std::any_of(doc.begin(), doc.end(), [](const json& m) { return m["mission"] == "extra" && m["owner"] == "CStation1"; });
  });
  EXPECT_TRUE(listed);
  ASSERT_FALSE(p.agents.empty());
  const json& last = p.agents.back();
  ASSERT_EQ(last.size(), 2u);
  EXPECT_EQ(last[0]["robot"], "Robo0");
  EXPECT_EQ(last[1]["robot"], "Robo1");
  EXPECT_TRUE(last[0].contains("battery"));
}

TEST(MissionInterface, AgentStatusFollowsTheHistory) {
  web::Scene scene;
  scene.robots = {{"A", "generic_ugv", "ugv"}};
  history::History h(3);
  h[0].kind = history::Kind::robot_sample;
  h[0].robot = "A";
  h[0].position = {1, 2, 0};
  h[0].battery = 77;
  h[0].time = 3;
  h[1].kind = history::Kind::execution_began;
  h[1].robot = "A";
  h[1].mission = "m1";
  h[2].kind = history::Kind::robot_sample;
  h[2].robot = "B";
  auto agents = json::parse(agents_json(h, scene));
  ASSERT_EQ(agents.size(), 1u);
  EXPECT_EQ(agents[0]["mission"], "m1");
  EXPECT_EQ(agents[0]["battery"], 77);
  EXPECT_EQ(agents[0]["x"], 1);
  history::Event ended = h[1];
  ended.kind = history::Kind::execution_ended;
  h.push_back(ended);
  agents = json::parse(agents_json(h, scene));
  EXPECT_EQ(agents[0]["mission"], "");
}

} // namespace
} // namespace hemuro::ros_bridge
