#include "cluster/node_chaos.hpp"

#include "cluster/launcher.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>

namespace hemuro::cluster {

std::vector<std::string> draw_node_faults(std::uint64_t seed, std::size_t run, unsigned robots_nodes, double horizon) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + run + 1);
  if (robots_nodes < 2) return {};  // one robots node: losing it would leave no robot
  std::vector<unsigned> order(robots_nodes);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  const unsigned count = 1 + static_cast<unsigned>(rng() % (robots_nodes - 1));  // never all of them
  std::uniform_real_distribution<double> at(1.0, std::max(2.0, horizon));
  std::uniform_real_distribution<double> pause(2.0, 20.0);
  std::vector<std::string> faults;
  for (unsigned i = 0; i < count; ++i) {
    const std::string node = robots_node_name(order[i]);
    char text[128];
    switch (rng() % 4) {
      case 0:
        std::snprintf(text, sizeof text, "stop %s at %.2f", node.c_str(), at(rng));
        break;
      case 1:
        std::snprintf(text, sizeof text, "stop %s at %.2f for %.2f", node.c_str(), at(rng), pause(rng));
        break;
      default:
        std::snprintf(text, sizeof text, "kill %s at %.2f", node.c_str(), at(rng));
        break;
    }
    faults.emplace_back(text);
  }
  return faults;
}

namespace {

// The run's verdict from its summary.json: violations as lines; false when there is no summary.
bool read_verdict(const std::filesystem::path& file, NodeChaosRun& r) {
  std::ifstream in(file);
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    r.verdict_ok = j.at("verdict").at("ok").get<bool>();
    for (const auto& v : j.at("verdict").at("violations")) {
      char text[64];
      std::snprintf(text, sizeof text, " at %.2f s: ", v.at("time_s").get<double>());
      r.violations.push_back(v.at("invariant").get<std::string>() + text + v.at("detail").get<std::string>());
    }
    return true;
  } catch (const std::exception& e) {
    r.violations.push_back(std::string{"summary.json cannot be read: "} + e.what());
    return false;
  }
}

} // namespace

NodeChaosReport run_node_chaos(const NodeChaosOptions& o, const std::function<void(const NodeChaosRun&)>& on_run) {
  NodeChaosReport report;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < o.runs; ++i) {
    NodeChaosRun r;
    r.index = i;
    r.faults = draw_node_faults(o.seed, i, static_cast<unsigned>(o.deal.size()), o.horizon);
    for (const auto& f : r.faults)
      ++report.faults_by_kind[f.rfind("kill", 0) == 0 ? "kill" : f.find(" for ") != std::string::npos ? "stop-for" : "stop"];
    char name[32];
    std::snprintf(name, sizeof name, "run-%03zu", i);
    const auto dir = o.out / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    LocalRunPlan plan;
    plan.program = o.program;
    plan.scenario = o.scenario;
    for (const auto& s : o.settings) plan.common.insert(plan.common.end(), {"--set", s});
    char factor[64];
    std::snprintf(factor, sizeof factor, "--realtime=%g", o.realtime);
    plan.world = {"--out", dir.string(), factor, "--quiet"};
    for (const auto& f : r.faults) plan.world.insert(plan.world.end(), {"--node-fault", f});
    plan.robots = o.deal;
    plan.port_file = dir / ".world-node-port";
    plan.quiet = true;
    const LocalRunEnd end = run_local_nodes(plan);
    r.exit_code = end.exit_code;
    if (!end.message.empty()) r.violations.push_back(end.message);
    if (!read_verdict(dir / "summary.json", r) && r.violations.empty()) r.violations.push_back("no summary.json");
    if (r.exit_code != 0 && r.violations.empty())
      r.violations.push_back("the run exited with code " + std::to_string(r.exit_code));
    ++report.runs;
    if (r.ok()) {
      std::filesystem::remove_all(dir);
    } else {
      r.kept = dir;
      ++report.violations;
      report.failures.push_back(r);
    }
    on_run(r);
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

} // namespace hemuro::cluster
