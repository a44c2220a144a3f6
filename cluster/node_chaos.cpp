#include "cluster/node_chaos.hpp"

#include "cluster/launcher.hpp"
#include "runtime/interrupt.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <mutex>
#include <random>
#include <thread>

namespace hemuro::cluster {

std::vector<std::string> draw_node_faults(std::uint64_t seed, std::size_t run, unsigned robots_nodes, double horizon,
                                          double time_scale, bool owners_node) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + run + 1);
  if (robots_nodes < 2) return {};  // one robots node: losing it would leave no robot
  std::vector<unsigned> order(robots_nodes);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  const unsigned count = 1 + static_cast<unsigned>(rng() % (robots_nodes - 1));  // never all of them
  std::uniform_real_distribution<double> at(1.0, std::max(2.0, horizon));
  std::uniform_real_distribution<double> pause(0.5 * time_scale, 4.0 * time_scale);
  std::vector<std::string> faults;
  for (unsigned i = 0; i < count; ++i) {
    const std::string name = robots_node_name(order[i]);
    char text[128];
    const double t = at(rng);
    switch (rng() % 6) {
      case 0: std::snprintf(text, sizeof text, "stop %s at %.2f", name.c_str(), t); break;
      case 1: std::snprintf(text, sizeof text, "stop %s at %.2f for %.2f", name.c_str(), t, pause(rng)); break;
      case 2: std::snprintf(text, sizeof text, "kill %s at %.2f", name.c_str(), t); break;
      case 3: std::snprintf(text, sizeof text, "cut %s at %.2f", name.c_str(), t); break;
      default: std::snprintf(text, sizeof text, "cut %s at %.2f for %.2f", name.c_str(), t, pause(rng)); break;
    }
    faults.emplace_back(text);
  }
  if (owners_node && rng() % 2 == 0) {
    const std::string name{owners_node_name};
    char text[128];
    const double t = at(rng);
    switch (rng() % 3) {
      case 0: std::snprintf(text, sizeof text, "kill %s at %.2f", name.c_str(), t); break;
      case 1: std::snprintf(text, sizeof text, "stop %s at %.2f", name.c_str(), t); break;
      default: std::snprintf(text, sizeof text, "stop %s at %.2f for %.2f", name.c_str(), t, pause(rng)); break;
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
    auto& m = r.missions;
    m.missions = j.at("missions_declared").get<std::size_t>();
    m.completed = j.at("missions_completed").get<std::size_t>();
    m.failed = j.at("missions_failed").get<std::size_t>();
    m.cancelled = j.at("missions_cancelled").get<std::size_t>();
    m.lost = j.at("missions_lost").get<std::size_t>();
    m.unfinished = j.at("missions_unfinished").get<std::size_t>();
    if (j.contains("missions_failed_by_reason"))
      m.failed_by_reason = j.at("missions_failed_by_reason").get<std::map<std::string, std::uint64_t>>();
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

namespace {

// One schedule's run, in its own folder (removed when it passes).
NodeChaosRun run_one(const NodeChaosOptions& o, std::size_t i) {
  NodeChaosRun r;
  r.index = i;
  r.faults = draw_node_faults(o.seed, i, static_cast<unsigned>(o.deal.size()), o.horizon, o.realtime, !o.owners.empty());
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
  if (o.expires_after > 0) {
    char expires[64];
    std::snprintf(expires, sizeof expires, "%.17g", o.expires_after);
    plan.world.insert(plan.world.end(), {"--expires-after", expires});
  }
  plan.wall_limit = o.wall_limit;
  if (!o.owners.empty()) plan.world.insert(plan.world.end(), {"--owners", "none"});
  plan.owners = o.owners;
  for (const auto& f : r.faults) {
    plan.world.insert(plan.world.end(), {"--node-fault", f});
    if (const auto fault = parse_node_fault(f); fault.kind == NodeFault::Kind::cut) plan.cuts.push_back(fault);
  }
  plan.time_scale = o.realtime;
  plan.robots = o.deal;
  plan.port_file = dir / ".world-node-port";
  plan.quiet = true;
  const LocalRunEnd end = run_local_nodes(plan);
  r.exit_code = end.exit_code;
  r.cuts = end.cuts;
  if (!end.message.empty()) r.violations.push_back(end.message);
  if (!read_verdict(dir / "summary.json", r) && r.violations.empty()) r.violations.push_back("no summary.json");
  if (r.exit_code != 0 && r.violations.empty())
    r.violations.push_back("the run exited with code " + std::to_string(r.exit_code));
  if (r.ok()) std::filesystem::remove_all(dir);
  else r.kept = dir;
  return r;
}

} // namespace

NodeChaosReport run_node_chaos(const NodeChaosOptions& o, const std::function<void(const NodeChaosRun&)>& on_run) {
  NodeChaosReport report;
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < o.runs;) {
      if (runtime::interrupt_requested()) return;
      try {
        NodeChaosRun r = run_one(o, i);
        std::lock_guard lock(mutex);
        if (r.exit_code == 130 && runtime::interrupt_requested()) continue;  // interrupted: not counted
        ++report.runs;
        report.missions.add(r.missions);
        for (const auto& f : r.faults) ++report.faults_by_kind[kind_name(parse_node_fault(f))];
        for (const auto& c : r.cuts) report.rejoins += !c.rejoined.empty();
        if (!r.ok()) {
          ++report.violations;
          report.failures.push_back(r);
        }
        on_run(r);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        next = o.runs;
      }
    }
  };
  std::vector<std::thread> workers;
  for (unsigned j = 1; j < std::max(1u, o.jobs); ++j) workers.emplace_back(work);
  work();
  for (auto& w : workers) w.join();
  if (error) std::rethrow_exception(error);
  std::sort(report.failures.begin(), report.failures.end(),
            [](const NodeChaosRun& a, const NodeChaosRun& b) { return a.index < b.index; });
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.interrupted = runtime::interrupt_requested();
  report.max_failed_share = o.max_failed_share;
  if (report.missions.failed_share() > o.max_failed_share) ++report.violations;
  return report;
}

} // namespace hemuro::cluster
