// The ros backend against a real roscore on loopback and fake ROS robots (fake_move_base): the empty
// scenario's four missions, one robot's first goal aborted by its action server and re-auctioned.

#include "ros/ros_run.hpp"
#include "ros_test_support.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hemuro {
namespace {

// Simulated seconds per wall second, for hemuro and the fake robots alike; a sanitizer build runs
// 5-15 times slower, so its wall clock goes slower too.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr double time_scale = 2.0;
#else
constexpr double time_scale = 10.0;
#endif

std::string scaled(double v) { return std::to_string(v); }

class RosBackend : public ::testing::Test {
protected:
  void SetUp() override {
    if (const auto why = test::ros_missing(); !why.empty()) GTEST_SKIP() << why;
  }
  void TearDown() override {
    if (test::ros_missing().empty()) shared_graph().stop_robots();
  }
  static test::RosGraph& shared_graph() {
    static test::RosGraph graph;
    return graph;
  }
};

TEST_F(RosBackend, EmptyScenarioCompletesWithAnAbortedGoalReauctioned) {
  test::RosGraph& graph = shared_graph();
  const auto middleware = graph.connect();
  // The scenario's starts; Robo0 reports 90 % although the scenario says 100: the reading wins.
  graph.start({"Robo0", 4, 7, {"--speed", "1", "--time-scale", scaled(time_scale), "--battery", "90", "--drain", "0.1"}});
  graph.start({"Robo1", -2, 7, {"--speed", "1", "--time-scale", scaled(time_scale), "--abort-goals", "1"}});
  ASSERT_TRUE(graph.wait_for_robots(middleware, {"Robo0", "Robo1"})) << "the fake robots did not come up";

  runtime::PreparedRun run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty_ros.yaml");
  ASSERT_EQ(run.backend, "ros");
  run.scenario.max_time = 400;  // 40 s of wall time at most
  runtime::RunOptions options;
  options.realtime = time_scale;
  options.journal_sync = false;
  ros_bridge::RosRunOptions ros;
  ros.world.server_timeout = 60.0;
  const auto interface = ros_bridge::use_ros_backend(run, options, ros);
  const runtime::RunResult result = runtime::run_scenario(run, options);
  EXPECT_TRUE(graph.all_running());

  EXPECT_EQ(result.summary.end_reason, "all_missions_done");
  EXPECT_EQ(result.summary.missions_completed, 4u);
  EXPECT_TRUE(result.summary.verdict.ok());
  const auto aborted = std::find_if(result.history.begin(), result.history.end(), [](const history::Event& e) {
    return e.kind == history::Kind::mission_reallocated && e.robot == "Robo1" &&
           e.detail.find("aborted by /Robo1/move_base") != std::string::npos;
  });
  ASSERT_NE(aborted, result.history.end()) << "no mission was re-auctioned after Robo1's server aborted";
  const auto row = std::find_if(result.missions.begin(), result.missions.end(),
                                [&](const history::MissionRow& r) { return r.id == aborted->mission; });
  ASSERT_NE(row, result.missions.end());
  EXPECT_EQ(row->status, "Complete");
  EXPECT_GE(row->auctions, 2u);

  // Robo0's battery is its reading (90 %, draining as it drives), never the scenario's 100 %.
  double robo0_max = 0, robo0_min = 100;
  for (const auto& e : result.history)
    if (e.kind == history::Kind::robot_sample && e.robot == "Robo0" && e.time > 10.0) {
      robo0_max = std::max(robo0_max, e.battery);
      robo0_min = std::min(robo0_min, e.battery);
    }
  EXPECT_LE(robo0_max, 90.0 + 1e-6);
  EXPECT_LT(robo0_min, 90.0);
}

TEST_F(RosBackend, MissionsComeInAndStatusGoesOutOverRos) {
  test::RosGraph& graph = shared_graph();
  const auto middleware = graph.connect();
  graph.start({"Robo0", 4, 7, {"--speed", "1", "--time-scale", scaled(time_scale)}});
  graph.start({"Robo1", -2, 7, {"--speed", "1", "--time-scale", scaled(time_scale)}});
  ASSERT_TRUE(graph.wait_for_robots(middleware, {"Robo0", "Robo1"})) << "the fake robots did not come up";

  runtime::PreparedRun run = runtime::prepare_run(std::string(HEMURO_SOURCE_DIR) + "/scenarios/empty_ros.yaml");
  run.scenario.max_time = 400;
  runtime::RunOptions options;
  options.realtime = time_scale;
  options.journal_sync = false;
  ros_bridge::RosRunOptions ros;
  ros.world.server_timeout = 60.0;
  ros.interface.status_period = 0.2;
  const auto interface = ros_bridge::use_ros_backend(run, options, ros);
  // A ROS client of hemuro: rostopic, listening to the answers and the agents, then adding a mission,
  // again twice a second until the run ends: a single latched publication is lost when hemuro's
  // subscription connects more than rostopic's 3 s later (seen on a loaded machine); the book refuses
  // the repeats by their id.
  auto answers = graph.tool({ROSTOPIC, "echo", "-n", "1", "/hemuro/answers"}, "answers.log");
  auto agents = graph.tool({ROSTOPIC, "echo", "-n", "1", "/hemuro/agents"}, "agents.log");
  auto missions = graph.tool({ROSTOPIC, "echo", "/hemuro/missions"}, "missions.log");  // every one, until stopped
  auto add = graph.tool({ROSTOPIC, "pub", "-r", "2", "/hemuro/add_mission", "std_msgs/String",
                         R"(data: '{"task": "inspectPlace", "goals": ["BigRoom03"], "deadline": 80, "owner": "CStation1", "id": "ros_extra"}')"},
                        "add.log");
  const runtime::RunResult result = runtime::run_scenario(run, options);
  add->stop();

  EXPECT_EQ(result.summary.missions_completed, 5u);
  EXPECT_TRUE(std::any_of(result.missions.begin(), result.missions.end(),
                          [](const auto& r) { return r.id == "ros_extra" && r.status == "Complete"; }));
  EXPECT_TRUE(graph.wait_for_text("answers.log", "ros_extra")) << graph.read("answers.log");
  EXPECT_TRUE(graph.wait_for_text("agents.log", "Robo1")) << graph.read("agents.log");
  EXPECT_TRUE(graph.wait_for_text("missions.log", "ros_extra")) << graph.read("missions.log");
}

TEST_F(RosBackend, ARobotWithoutActionServerFailsItsGoalClearly) {
  test::RosGraph& graph = shared_graph();
  auto middleware = graph.connect();
  auto session = middleware->robots();
  auto link = session->robot("Nobody");
  EXPECT_EQ(link->action_name(), "/Nobody/move_base");
  for (int i = 0; i < 20; ++i) session->spin();
  EXPECT_FALSE(link->server_connected());
  EXPECT_FALSE(link->pose().has_value());
  EXPECT_FALSE(link->battery().has_value());
}

} // namespace
} // namespace hemuro
