// Distributed runs through the binary, on loopback: `hemuro run --nodes N` starts the world node and
// N - 1 robots nodes as processes; node faults kill (SIGKILL) or freeze (SIGSTOP) a robots node
// mid-mission. Every run is bounded by its deadline and ends its processes by pid.

#include "cli_process.hpp"
#include "history/jsonl.hpp"
#include "history/missions.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <string>
#include <vector>

namespace hemuro {
namespace {

namespace fs = std::filesystem;

// 10 simulated seconds per wall second: the empty scenario's missions take a few wall seconds, and the
// world's 20 Hz steps (200 a wall second) stay far from what two busy cores can keep up with.
const std::string factor = "--realtime=10";

fs::path out_dir(const std::string& name) {
  const fs::path dir = fs::path(HEMURO_TEST_OUT) / name;
  fs::remove_all(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file << " is missing";
  return in.good() ? nlohmann::json::parse(in) : nlohmann::json{};
}

// Mission id -> status, from the run's history.
std::map<std::string, std::string> outcomes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& row : history::mission_rows(history::read_jsonl(dir / "history.jsonl"))) out[row.id] = row.status;
  return out;
}

std::string why(const test::CliRun& r) { return "exit " + std::to_string(r.exit_code) + "\nstdout:\n" + r.out + "\nstderr:\n" + r.err; }

void expect_outputs(const fs::path& dir) {
  for (const char* f : {"events.log", "missions.csv", "summary.json", "history.jsonl", "nodes.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f << " missing in " << dir;
}

// The robots of the node named `node`, from nodes.json.
nlohmann::json node_named(const nlohmann::json& nodes, const std::string& node) {
  for (const auto& n : nodes)
    if (n["name"] == node) return n;
  ADD_FAILURE() << "no node " << node << " in nodes.json: " << nodes.dump();
  return {};
}

TEST(Nodes, EmptyScenarioOnThreeNodesCompletesEveryMissionAsInOneProcess) {
  const fs::path single = out_dir("single"), nodes = out_dir("three_nodes");
  const auto one = test::run_hemuro({"run", "scenarios/empty.yaml", "--quiet", "--out", single.string()});
  ASSERT_EQ(one.exit_code, 0) << why(one);
  const auto three = test::run_hemuro({"run", "scenarios/empty.yaml", "--nodes", "3", factor, "--quiet", "--out",
                                       nodes.string()}, {.deadline_s = 60});
  ASSERT_EQ(three.exit_code, 0) << why(three);
  expect_outputs(nodes);
  EXPECT_NE(three.out.find("4 offered, 4 completed, 0 failed, 0 lost"), std::string::npos) << three.out;
  const auto expected = outcomes(single);
  ASSERT_EQ(expected.size(), 4u);
  EXPECT_EQ(outcomes(nodes), expected);
  const auto summary = read_json(nodes / "summary.json");
  EXPECT_TRUE(summary["verdict"]["ok"].get<bool>()) << summary["verdict"].dump(2);
  EXPECT_EQ(summary["time"], "realtime");
  const auto list = read_json(nodes / "nodes.json");
  ASSERT_EQ(list.size(), 2u) << list.dump();
  for (const auto& n : list) {
    EXPECT_EQ(n["state"], "ended") << n.dump();
    EXPECT_EQ(n["robots"].size(), 1u);
  }
  // Both robots worked, each in its own process: their executions are in the world node's history.
  const auto s = read_json(nodes / "summary.json");
  std::size_t done = 0;
  for (const auto& [name, r] : s["robots"].items()) done += r["missions_completed"].get<std::size_t>();
  EXPECT_EQ(done, 4u);
  std::printf("single-process (virtual time) wall %.3f s; 3 nodes at %s wall %.3f s\n", one.wall_s, factor.c_str(),
              three.wall_s);
}

// A robots node killed mid-mission: detected, its robot traced down, its mission re-auctioned to the
// robot on the other node, completed; the checker finds no mission lost or run twice.
TEST(Nodes, KilledRobotsNodeMidMissionLosesNothing) {
  const fs::path dir = out_dir("killed");
  const auto r = test::run_hemuro({"run", "scenarios/empty.yaml", "--nodes", "3", factor, "--quiet", "--out",
                                   dir.string(), "--node-fault", "kill node1 at 10"}, {.deadline_s = 90});
  ASSERT_EQ(r.exit_code, 0) << why(r);
  expect_outputs(dir);
  const auto summary = read_json(dir / "summary.json");
  EXPECT_TRUE(summary["verdict"]["ok"].get<bool>()) << summary["verdict"].dump(2);
  EXPECT_EQ(summary["missions_completed"], 4);
  EXPECT_EQ(summary["missions_lost"], 0);
  const auto node = node_named(read_json(dir / "nodes.json"), "node1");
  ASSERT_EQ(node["state"], "lost") << node.dump();
  EXPECT_LT(node["detection_s"].get<double>(), 3.0) << node.dump();
  const std::string robot = node["robots"][0];
  // It was mid-mission: an execution began before the kill and never ended on it; that mission was
  // re-auctioned and completed by the other robot.
  const auto history = history::read_jsonl(dir / "history.jsonl");
  std::string running;
  for (const auto& e : history) {
    if (e.time >= 10.0) break;
    if (e.robot == robot && e.kind == history::Kind::execution_began) running = e.mission;
    if (e.robot == robot && e.kind == history::Kind::execution_ended) running.clear();
  }
  ASSERT_FALSE(running.empty()) << robot << " ran no mission when its node was killed";
  bool down = false, reallocated = false;
  for (const auto& e : history) {
    down = down || (e.kind == history::Kind::actor_down && e.name == robot);
    reallocated = reallocated || (e.kind == history::Kind::mission_reallocated && e.mission == running);
  }
  EXPECT_TRUE(down) << robot << " is never traced down";
  EXPECT_TRUE(reallocated) << running << " was not re-auctioned";
  for (const auto& row : history::mission_rows(history)) {
    EXPECT_EQ(row.status, "Complete") << row.id;
    if (row.id == running) EXPECT_NE(row.executor, robot);
  }
  std::printf("SIGKILL detected after %.3f s\n", node["detection_s"].get<double>());
}

// A frozen robots node (SIGSTOP): its sockets stay open, only the heartbeats can tell. Detected in < 3 s.
TEST(Nodes, StoppedRobotsNodeIsDetectedWithinThreeSeconds) {
  const fs::path dir = out_dir("stopped");
  const auto r = test::run_hemuro({"run", "scenarios/empty.yaml", "--nodes", "3", factor, "--quiet", "--out",
                                   dir.string(), "--node-fault", "stop node2 at 8"}, {.deadline_s = 90});
  ASSERT_EQ(r.exit_code, 0) << why(r);
  const auto summary = read_json(dir / "summary.json");
  EXPECT_TRUE(summary["verdict"]["ok"].get<bool>()) << summary["verdict"].dump(2);
  EXPECT_EQ(summary["missions_completed"], 4);
  const auto node = node_named(read_json(dir / "nodes.json"), "node2");
  ASSERT_EQ(node["state"], "lost") << node.dump();
  const double detection = node["detection_s"].get<double>();
  EXPECT_LT(detection, 3.0) << node.dump();
  EXPECT_GT(detection, 0.5) << "a frozen node cannot be seen at once: only a missing heartbeat tells " << node.dump();
  std::printf("SIGSTOP detected after %.3f s\n", detection);
}

}  // namespace
}  // namespace hemuro
