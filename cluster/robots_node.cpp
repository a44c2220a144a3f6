#include "cluster/robots_node.hpp"

#include "actors/scenario_tree.hpp"
#include "cluster/middleman.hpp"
#include "cluster/node_roles.hpp"
#include "cluster/remote_journal.hpp"
#include "cluster/scenario_digest.hpp"
#include "protocols/cluster.hpp"
#include "protocols/registry.hpp"
#include "runtime/fleet_setup.hpp"
#include "runtime/interrupt.hpp"
#include "runtime/run_actors.hpp"
#include "storage/journal.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/io/middleman.hpp>
#include <caf/openssl/manager.hpp>
#include <caf/scoped_actor.hpp>
#include <caf/send.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

namespace hemuro::cluster {

namespace {

using wall = std::chrono::steady_clock;

std::string this_host() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return {};
  return name;
}

// Why a welcome cannot be used, or "".
std::string check_welcome(const proto::NodeWelcome& w) {
  if (!w.recorder || !w.directory || !w.logger || !w.world) return "it lacks a service's handle";
  if (!std::isfinite(w.time_scale) || w.time_scale <= 0 || w.time_scale > 2000)
    return "its time factor is not in (0, 2000]";
  if (w.log_level > static_cast<std::uint8_t>(actors::LogLevel::off)) return "its log level is unknown";
  if (w.trace_level > static_cast<std::uint8_t>(actors::TraceLevel::missions)) return "its trace level is unknown";
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto origin = std::chrono::nanoseconds(w.origin_unix_ns);
  if (origin > now + std::chrono::hours(24) || origin < now - std::chrono::hours(24 * 30))
    return "its clock's origin is more than a day from this host's clock";
  return {};
}

struct Outcome {
  std::promise<RobotsNodeEnd> promise;
  bool set = false;
  void finish(int code, std::string message) {
    if (std::exchange(set, true)) return;
    promise.set_value({code, std::move(message)});
  }
};

constexpr int retry_join = -1;  // join_and_run: the link broke before the welcome (never an exit code)

// A connection to the world node's hub, tried until `deadline`; none when nothing answered by then
// (`last_error` says why).
std::optional<caf::actor> connect_to_hub(caf::actor_system& sys, const RobotsNodeOptions& options, wall::time_point deadline,
                                         std::string& last_error) {
  // Through the middleman's actor (TLS: the OpenSSL manager's), each attempt bounded: a peer that
  // accepts the connection and never completes the handshake (a plain node at a TLS port, or the other
  // way round) costs one attempt, not the process.
  const caf::io::middleman_actor manager =
    options.tls.enabled() ? sys.openssl_manager().actor_handle() : sys.middleman().actor_handle();
  for (;;) {
    const auto left = std::chrono::duration<double>(deadline - wall::now()).count();
    if (left <= 0) return std::nullopt;
    caf::scoped_actor self{sys};
    const auto attempt = std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(std::min(left, 5.0)));
    std::optional<caf::actor> hub;
    self->request(manager, attempt, caf::connect_atom::value, options.join.host, options.join.port)
      .receive(
        [&](const caf::node_id&, caf::strong_actor_ptr& ptr, const std::set<std::string>&) {
          if (ptr) hub = caf::actor_cast<caf::actor>(std::move(ptr));
          else last_error = "no actor is published there";
        },
        [&](const caf::error& e) { last_error = sys.render(e); });
    if (hub) return hub;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

// Joins the run through `hub` and hosts this node's part of it until the run ends; retry_join when the
// link broke before the welcome.
RobotsNodeEnd join_and_run(caf::actor_system& sys, caf::actor hub, const RobotsNodeOptions& options,
                           const runtime::PreparedRun& run, const actors::ScenarioTree& tree,
                           const std::vector<actors::RobotAgentConfig>& robots,
                           const std::vector<actors::OwnerConfig>& owners,
                           const std::vector<actors::StationConfig>& stations) {
  const std::string where = to_string(options.join);
  auto outcome = std::make_shared<Outcome>();
  auto ended = outcome->promise.get_future();
  proto::JoinNode join;
  join.node = options.name;
  join.robots = options.robots;
  join.owners = options.owners;
  join.stations = options.stations;
  join.scenario = scenario_digest(run.scenario);
  join.host = this_host();
  join.pid = static_cast<std::int32_t>(getpid());
  const auto supervision = tree.supervision;

  const caf::actor node = sys.spawn([=](caf::event_based_actor* self) mutable -> caf::behavior {
    auto fleet = std::make_shared<caf::actor>();
    auto owner_root = std::make_shared<caf::actor>();
    auto station_root = std::make_shared<caf::actor>();
    auto owner_env = std::make_shared<std::optional<actors::Environment>>();
    auto counters = std::make_shared<std::shared_ptr<actors::MessageCounters>>();
    auto welcomed = std::make_shared<bool>(false);
    join.agent = caf::actor_cast<proto::NodeAgent>(self);
    self->monitor(hub);
    self->set_down_handler([self, hub, fleet, owner_root, station_root, outcome, where, welcomed](caf::down_msg& d) {
      const auto roots = {fleet.get(), owner_root.get(), station_root.get()};
      if (d.source == hub.address()) {
        for (const auto* root : roots)
          if (*root) self->send_exit(*root, caf::exit_reason::kill);
        if (*welcomed)
          outcome->finish(exit_world_lost, "the world node at " + where + " is gone (" + to_string(d.reason) +
                                               "): the run ended without it");
        else
          outcome->finish(retry_join, "the link to the world node at " + where + " broke before its welcome (" +
                                        to_string(d.reason) + ")");
        self->quit();
      } else if (std::any_of(roots.begin(), roots.end(), [&](const auto* r) { return *r && d.source == r->address(); })) {
        const char* which = *fleet && d.source == fleet->address()           ? "fleet"
                            : *owner_root && d.source == owner_root->address() ? "owner"
                                                                                 : "station";
        for (const auto* other : roots)
          if (*other && d.source != other->address()) self->send_exit(*other, caf::exit_reason::kill);
        outcome->finish(1, std::string{"this node's "} + which + " supervisor gave up (" + to_string(d.reason) + ")");
        self->quit();
      }
    });
    self->request(hub, std::chrono::minutes(10), join)
      .then(
        [=](const proto::NodeWelcome& w) {
          *welcomed = true;
          if (!w.refused.empty()) {
            outcome->finish(1, "the world node at " + where + " refused this node: " + w.refused);
            return self->quit();
          }
          if (auto why = check_welcome(w); !why.empty()) {
            outcome->finish(1, "the world node's welcome cannot be used: " + why);
            return self->quit();
          }
          auto context = std::make_shared<actors::RunContext>();
          context->time_scale = w.time_scale;
          context->seed = w.seed;
          context->log_level = static_cast<actors::LogLevel>(w.log_level);
          context->trace_level = static_cast<actors::TraceLevel>(w.trace_level);
          context->trace_samples = w.trace_samples;
          context->journals = storage::memory_journals();
          *counters = context->counters;
          const auto since_origin = std::chrono::system_clock::now().time_since_epoch() -
                                    std::chrono::nanoseconds(w.origin_unix_ns);
          context->origin = self->clock().now() - std::chrono::duration_cast<caf::timespan>(since_origin);
          actors::Environment env{context, {w.logger, w.directory, w.world, w.recorder}};
          if (!robots.empty()) {
            auto root = actors::spawn_fleet_supervisor(self->system(), env, robots, supervision);
            *fleet = caf::actor_cast<caf::actor>(root);
            self->monitor(*fleet);
            spdlog::info("node {}: running {} robots", join.node, robots.size());
          }
          if (!stations.empty()) {
            auto root = actors::spawn_station_supervisor(self->system(), env, stations, supervision);
            *station_root = caf::actor_cast<caf::actor>(root);
            self->monitor(*station_root);
            spdlog::info("node {}: running {} stations", join.node, stations.size());
          }
          if (!owners.empty()) {
            auto owner_context = std::make_shared<actors::RunContext>(*context);
            owner_context->journals =
              remote_journals(self->system(), caf::actor_cast<proto::NodeHub>(hub), {w.journal_lease});
            *owner_env = actors::Environment{owner_context, env.services};
          }
        },
        [=](const caf::error& e) {
          // Unanswered because the link broke: the down message says so (and the node joins again).
          if (e == caf::sec::request_receiver_down) return;
          outcome->finish(1, "the world node at " + where + " did not answer the join: " + self->system().render(e));
          self->quit();
        });
    return {
      [=](proto::StartOwners) {
        if (*owner_root || !*owner_env) return;
        auto root = actors::spawn_owner_supervisor(self->system(), **owner_env, owners, supervision);
        *owner_root = caf::actor_cast<caf::actor>(root);
        self->monitor(*owner_root);
        spdlog::info("node {}: running {} owners", join.node, owners.size());
      },
      [=](const proto::EndNode& end) {
        if (*fleet) self->send_exit(*fleet, caf::exit_reason::user_shutdown);
        if (*owner_root) self->send_exit(*owner_root, caf::exit_reason::user_shutdown);
        if (*station_root) self->send_exit(*station_root, caf::exit_reason::user_shutdown);
        spdlog::info("node {}: the run ended ({})", join.node, end.reason);
        proto::NodeCounts counts;
        if (*counters)
          for (const auto& k : (*counters)->received) counts.received.push_back(k.load(std::memory_order_relaxed));
        outcome->finish(0, "");
        self->quit();
        return counts;
      },
    };
  });
  // SIGTERM or Ctrl-C (runtime/interrupt.hpp): the node ends its robots as at the run's end, and exits.
  while (ended.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready)
    if (runtime::interrupt_requested()) {
      caf::anon_send(node, proto::EndNode{"interrupted"});
      RobotsNodeEnd end = ended.get();
      return end.exit_code == 0 ? RobotsNodeEnd{exit_interrupted, "interrupted"} : end;
    }
  return ended.get();
}

} // namespace

RobotsNodeEnd run_robots_node(const runtime::PreparedRun& run, const RobotsNodeOptions& options) {
  check_roles(scenario_roles(run.scenario), options.robots, options.owners, options.stations);
  if (options.robots.empty() && options.owners.empty() && options.stations.empty())
    throw std::invalid_argument("--robots: a node that joins hosts at least one robot, owner (--owners) or station "
                                "(--stations)");

  actors::ScenarioTree tree = runtime::make_scenario_tree(run);
  std::vector<actors::RobotAgentConfig> robots;
  for (auto& r : tree.robots)
    if (std::find(options.robots.begin(), options.robots.end(), r.robot.name) != options.robots.end())
      robots.push_back(std::move(r));
  std::vector<actors::StationConfig> stations;
  for (auto& st : tree.stations)
    if (std::find(options.stations.begin(), options.stations.end(), st.name) != options.stations.end())
      stations.push_back(std::move(st));
  std::vector<actors::OwnerConfig> owners;
  for (auto& o : tree.owners)
    if (std::find(options.owners.begin(), options.owners.end(), o.name) != options.owners.end())
      owners.push_back(std::move(o));

  caf::actor_system_config cfg;
  proto::register_protocols(cfg);
  cfg.set("scheduler.max-threads", 2);
  configure_middleman(cfg);
  if (options.tls.enabled()) configure_tls(cfg, options.tls);
  caf::actor_system sys{cfg};

  // The world node may start after us: try until the timeout.
  const std::string where = to_string(options.join);
  const auto deadline = wall::now() + std::chrono::duration_cast<wall::duration>(
                                        std::chrono::duration<double>(options.connect_timeout));
  std::string last_error = "nothing answered";
  std::string broke;  // why the last link broke before its welcome
  const auto gave_up = [&] {
    char text[64];
    std::snprintf(text, sizeof text, "%g", options.connect_timeout);
    if (!broke.empty())
      return RobotsNodeEnd{exit_world_lost, broke + ", and no world node answered again within " + text + " s (" + last_error + ")"};
    return RobotsNodeEnd{1, "--join " + where + ": no world node answered within " + text + " s (" + last_error + ")" +
                              (options.tls.enabled() ? "; with --tls the world node must use TLS too, with the same authority"
                                                     : "; a world node started with --tls accepts only TLS peers")};
  };
  for (;;) {
    auto hub = connect_to_hub(sys, options, deadline, last_error);
    if (runtime::interrupt_requested()) return {exit_interrupted, "interrupted before it joined"};
    if (!hub) return gave_up();
    spdlog::info("node {}: connected to the world node at {}", options.name, where);
    RobotsNodeEnd end = join_and_run(sys, *hub, options, run, tree, robots, owners, stations);
    if (end.exit_code != retry_join) {
      sys.await_all_actors_done();
      return end;
    }
    // The link broke before the welcome (a world node too busy to answer its heartbeats in time, say):
    // the world node forgets a node that left before the run started, so it may join again.
    broke = last_error = end.message;
    if (wall::now() >= deadline) return gave_up();
    spdlog::warn("node {}: {}; joining again", options.name, end.message);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

} // namespace hemuro::cluster
