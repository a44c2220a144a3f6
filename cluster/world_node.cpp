#include "cluster/world_node.hpp"

#include "cluster/basp_frame.hpp"
#include "cluster/basp_guard.hpp"
#include "cluster/middleman.hpp"
#include "cluster/node_roles.hpp"
#include "cluster/scenario_digest.hpp"
#include "runtime/outputs.hpp"
#include "runtime/run_actors.hpp"

#include <caf/io/middleman.hpp>
#include <caf/openssl/publish.hpp>
#include <caf/send.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace hemuro::cluster {

namespace {

std::string joined(const std::vector<std::string>& xs) {
  std::string out;
  for (const auto& x : xs) out += (out.empty() ? "" : ", ") + x;
  return out;
}

void write_port_file(const std::filesystem::path& file, std::uint16_t port) {
  if (file.empty()) return;
  const auto partial = std::filesystem::path(file.string() + ".partial");
  {
    std::ofstream out(partial, std::ios::trunc);
    out << port << "\n";
    if (!out) throw std::runtime_error(file.string() + ": cannot write the port file");
  }
  std::filesystem::rename(partial, file);
}

} // namespace

WorldNodeResult run_world_node(const runtime::PreparedRun& run, runtime::RunOptions options,
                               const WorldNodeOptions& node) {
  if (options.realtime <= 0)
    throw std::invalid_argument("a world node runs in real time only: give --realtime[=F] (a virtual clock across "
                                "nodes is not built yet)");
  if (options.control)
    throw std::invalid_argument("the dashboard (--web) does not run on a world node yet");
  const ScenarioRoles roles = scenario_roles(run.scenario);
  check_roles(roles, node.robots, node.owners.value_or(std::set<std::string>{}),
              node.stations.value_or(std::set<std::string>{}));
  const auto& scenario_robots = roles.robots;
  const auto& scenario_owners = roles.owners;
  const auto& scenario_stations = roles.stations;
  // Faults reach the actors of this process only (they are routed down its supervision tree).
  for (const auto& f : options.faults.faults)
    for (const auto& r : scenario_robots)
      if (!node.robots.count(r) && (f.target == r || f.target.rfind(r + "/", 0) == 0))
        throw std::invalid_argument("--fault '" + config::describe(f) + "': " + r +
                                    " runs on another node, and faults reach only the world node's actors "
                                    "(--node-fault kills or stops a whole node)");


  auto shared = std::make_shared<HubShared>();
  HubConfig hub_config;
  hub_config.scenario_robots = scenario_robots;
  for (const auto& r : scenario_robots)
    if (!node.robots.count(r)) hub_config.remote_robots.insert(r);
  hub_config.scenario_owners = scenario_owners;
  for (const auto& o : scenario_owners)
    if (node.owners && !node.owners->count(o)) {
      hub_config.remote_owners.insert(o);
      hub_config.standby[o] = std::make_shared<std::atomic<bool>>(true);
    }
  options.node.standby_owners = hub_config.standby;
  hub_config.scenario_stations = scenario_stations;
  for (const auto& st : scenario_stations)
    if (node.stations && !node.stations->count(st)) {
      hub_config.remote_stations.insert(st);
      hub_config.standby_stations[st] = std::make_shared<std::atomic<bool>>(true);
    }
  options.node.standby_stations = hub_config.standby_stations;
  hub_config.digest = scenario_digest(run.scenario);
  hub_config.faults = node.node_faults;
  hub_config.shared = shared;
  hub_config.rejoin_wait = node.join_timeout;
  options.drive.end_now = [shared, outer = options.drive.end_now]() -> std::string {
    if (outer)
      if (auto reason = outer(); !reason.empty()) return reason;
    std::lock_guard lock(shared->mutex);
    return shared->end_reason;
  };
  auto hub = std::make_shared<caf::actor>();
  std::unique_ptr<BaspGuard> guard;  // without TLS: in front of the middleman, whose port is on loopback

  options.node.local_robots = node.robots;
  options.node.configure = [&node](caf::actor_system_config& cfg) {
    configure_middleman(cfg);
    if (node.tls.enabled()) configure_tls(cfg, node.tls);
  };
  options.node.before_spawn = [&, hub, shared](caf::actor_system& sys) {
    *hub = spawn_node_hub(sys, hub_config);
    const char* host = node.listen.host.c_str();
    auto port = node.tls.enabled() ? caf::openssl::publish(*hub, node.listen.port, host, true)
                                   : sys.middleman().publish(*hub, 0, "127.0.0.1", true);
    std::string refusal = port ? "" : sys.render(port.error());
    if (port && !node.tls.enabled()) try {
        BaspGuardOptions guarding;
        guarding.known_types = known_type_names(sys.config());
        guard = std::make_unique<BaspGuard>(node.listen, *port, std::move(guarding));
        port = guard->port();
      } catch (const std::runtime_error& e) {
        refusal = e.what();
      }
    if (!refusal.empty()) {
      caf::anon_send_exit(*hub, caf::exit_reason::kill);
      throw std::runtime_error("--listen " + to_string(node.listen) + ": cannot listen there: " + refusal);
    }
    if (!is_loopback(node.listen.host) && !node.tls.enabled())
      spdlog::warn("listening on {} without authentication (no --tls): anyone who reaches the port can join the run",
                   to_string({node.listen.host, *port}));
    try {
      write_port_file(node.port_file, *port);
    } catch (...) {
      caf::anon_send_exit(*hub, caf::exit_reason::kill);
      throw;
    }
    if (node.on_listening) node.on_listening(*port);
    auto all_joined = shared->all_joined.get_future();
    const auto wait = std::chrono::duration<double>(node.join_timeout);
    if (all_joined.wait_for(wait) != std::future_status::ready) {
      std::vector<std::string> missing, missing_owners, missing_stations;
      {
        std::lock_guard lock(shared->mutex);
        missing = shared->missing;
        missing_owners = shared->missing_owners;
        missing_stations = shared->missing_stations;
      }
      caf::anon_send_exit(*hub, caf::exit_reason::kill);
      char text[64];
      std::snprintf(text, sizeof text, "%g", node.join_timeout);
      const auto listed = [](const std::vector<std::string>& xs) {
        std::string list;
        for (const auto& x : xs) list += (list.empty() ? "" : ",") + x;
        return list;
      };
      std::string what, flags;
      if (!missing.empty()) {
        what = "robots " + joined(missing);
        flags = " --robots " + listed(missing);
      }
      if (!missing_owners.empty()) {
        what += (what.empty() ? "owners " : " and owners ") + joined(missing_owners);
        flags += " --owners " + listed(missing_owners);
      }
      if (!missing_stations.empty()) {
        what += (what.empty() ? "stations " : " and stations ") + joined(missing_stations);
        flags += " --stations " + listed(missing_stations);
      }
      throw std::runtime_error("no node after " + std::string{text} + " s for the " + what +
                               " (start `hemuro node SCENARIO --join " + to_string({node.listen.host, *port}) + flags +
                               "`)");
    }
  };
  options.node.defer_owners = true;
  options.node.after_spawn = [hub, shared, &node](caf::actor_system&, const actors::Environment& env,
                                                  const caf::actor& root, std::int64_t origin) {
    if (!node.port_file.empty()) {  // for scripts and tests: when simulated time 0 was, on the system clock
      std::ofstream out(node.port_file, std::ios::app);
      out << "started " << origin << "\n";
    }
    {
      std::lock_guard lock(shared->mutex);
      shared->env = env;
      shared->root = root;
      shared->origin_unix_ns = origin;
    }
    start_hub(*hub);
  };
  std::vector<NodeReport> reports;
  options.node.ending = [hub, shared, &reports](caf::actor_system&, const std::string& reason) {
    auto done = shared->reports.get_future();
    end_hub(*hub, reason);
    if (done.wait_for(std::chrono::seconds(10)) == std::future_status::ready) reports = done.get();
    else spdlog::warn("the nodes' reports could not be collected at the run's end");
    caf::anon_send_exit(*hub, caf::exit_reason::user_shutdown);
  };

  WorldNodeResult result;
  result.run = runtime::run_scenario(run, options);
  result.nodes = std::move(reports);
  if (!options.out_dir.empty()) write_nodes_json(options.out_dir / "nodes.json", result.nodes);
  return result;
}

void write_nodes_json(const std::filesystem::path& file, const std::vector<NodeReport>& nodes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& n : nodes) {
    nlohmann::json j{{"name", n.name}, {"host", n.host}, {"pid", n.pid}, {"robots", n.robots}, {"state", n.state}};
    if (!n.owners.empty()) j["owners"] = n.owners;
    if (!n.stations.empty()) j["stations"] = n.stations;
    if (n.lost_at >= 0) {
      j["lost_at_s"] = n.lost_at;
      j["lost_reason"] = n.lost_reason;
    }
    if (!n.fault.empty()) j["fault"] = n.fault;
    if (n.fault_at >= 0) j["fault_at_s"] = n.fault_at;
    if (n.detection_s >= 0) j["detection_s"] = n.detection_s;
    out.push_back(std::move(j));
  }
  runtime::write_output(file, out.dump(2) + "\n");
}

} // namespace hemuro::cluster
