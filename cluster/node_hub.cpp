#include "cluster/node_hub.hpp"

#include "actors/mission_owner.hpp"
#include "actors/supervisor.hpp"
#include "protocols/cluster.hpp"
#include "storage/journal.hpp"

#include <caf/atom.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/message_view.hpp>
#include <caf/send.hpp>
#include <spdlog/spdlog.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <utility>
#include <variant>

namespace hemuro::cluster {

namespace {

using start_atom = caf::atom_constant<caf::atom("hubstart")>;
using end_atom = caf::atom_constant<caf::atom("hubend")>;
using end_wait_atom = caf::atom_constant<caf::atom("hubendwait")>;
using fault_atom = caf::atom_constant<caf::atom("nodefault")>;
using resume_atom = caf::atom_constant<caf::atom("noderesume")>;
using listed_atom = caf::atom_constant<caf::atom("nodelisted")>;
using orphan_atom = caf::atom_constant<caf::atom("noderobots")>;

using steady = std::chrono::steady_clock;

constexpr std::size_t max_name = 64;
constexpr std::size_t max_host = 255;
constexpr auto end_wait = std::chrono::seconds(3);

// A token only this process knows: control messages carry it, so that no peer can start or end the run.
std::uint64_t fresh_token() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

std::uint64_t& control_token() {
  static std::uint64_t token = fresh_token();
  return token;
}

bool good_name(const std::string& s) {
  if (s.empty() || s.size() > max_name) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.';
  });
}

// The parent process of `pid`, from /proc (0 when unknown).
pid_t parent_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return 0;
  const auto close = line.rfind(')');  // the command name may hold spaces and parentheses
  if (close == std::string::npos) return 0;
  std::istringstream rest(line.substr(close + 1));
  std::string state;
  long ppid = 0;
  rest >> state >> ppid;
  return static_cast<pid_t>(ppid);
}

std::string this_host() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return {};
  return name;
}

std::string joined(const std::vector<std::string>& xs) {
  std::string out;
  for (const auto& x : xs) out += (out.empty() ? "" : ", ") + x;
  return out;
}

// "Robo0, Robo1 and the owners of CStation1".
std::string hosted(const proto::JoinNode& j) {
  std::string out = joined(j.robots);
  if (!j.owners.empty()) out += (out.empty() ? "the owners of " : " and the owners of ") + joined(j.owners);
  if (!j.stations.empty()) out += (out.empty() ? "the stations " : " and the stations ") + joined(j.stations);
  return out;
}

proto::NodeWelcome refusal(std::string why) {
  proto::NodeWelcome w;
  w.refused = std::move(why);
  return w;
}

struct Node {
  proto::JoinNode join;
  std::uint64_t lease = 0;  // its owners' journal lease, valid while it is welcomed
  caf::response_promise answer;
  std::string state = "joining";
  double lost_at = -1.0;
  std::string lost_reason;
  std::string fault;
  double fault_at = -1.0;
  std::optional<steady::time_point> fault_wall;
  double detection_s = -1.0;
};

struct Hub {
  HubConfig config;
  std::map<std::string, Node> nodes;
  std::set<std::string> covered;  // remote robots with a node
  std::set<std::string> covered_owners;
  std::set<std::string> covered_stations;
  bool started = false;
  bool ending = false;
  std::optional<actors::Environment> env;
  std::size_t pending_ends = 0;
  bool reported = false;
  caf::actor root;
  bool owners_started = false;
  std::optional<steady::time_point> listing_since;

  double now(caf::event_based_actor* self) const {
    if (!env) return 0.0;
    return std::chrono::duration<double>(self->clock().now() - env->run->origin).count() * env->run->time_scale;
  }

  void log(caf::event_based_actor* self, std::string text) {
    spdlog::info("{}", text);
    if (env && env->run->log_level <= actors::LogLevel::info)
      self->send(env->services.logger, proto::LogLine{"cluster", std::move(text)});
  }

  void trace(caf::event_based_actor* self, history::Event e) {
    if (!env) return;
    e.time = now(self);
    self->send(env->services.recorder, proto::Trace{std::move(e)});
  }

  void publish_missing() {
    std::vector<std::string> missing, missing_owners, missing_stations;
    for (const auto& r : config.remote_robots)
      if (!covered.count(r)) missing.push_back(r);
    for (const auto& o : config.remote_owners)
      if (!covered_owners.count(o)) missing_owners.push_back(o);
    for (const auto& s : config.remote_stations)
      if (!covered_stations.count(s)) missing_stations.push_back(s);
    std::lock_guard lock(config.shared->mutex);
    config.shared->missing = missing;
    config.shared->missing_owners = missing_owners;
    config.shared->missing_stations = missing_stations;
    if (missing.empty() && missing_owners.empty() && missing_stations.empty() && !config.shared->all_joined_set) {
      config.shared->all_joined_set = true;
      config.shared->all_joined.set_value();
    }
  }

  // Why a join is refused, or "" when it is fine.
  // The robots of lost nodes that no node hosts now: a node may rejoin the run with them.
  std::set<std::string> orphans() const {
    std::set<std::string> lost, hosted;
    for (const auto& [name, n] : nodes)
      for (const auto& r : n.join.robots) (n.state == "lost" ? lost : hosted).insert(r);
    for (const auto& r : hosted) lost.erase(r);
    return lost;
  }

  std::string check(const proto::JoinNode& j) const {
    if (started && ending) return "the run is ending";
    if (started && orphans().empty())
      return "the run has started: a node may join it now only with the robots of a lost node (none is lost)";
    if (!good_name(j.node)) return "node name '" + j.node.substr(0, max_name) +
                                   "' is not 1 to 64 letters, digits, '-', '_' or '.'";
    if (nodes.count(j.node)) return "a node named '" + j.node + "' has joined already";
    if (j.host.size() > max_host) return "its host name is longer than 255 characters";
    if (!j.agent) return "it gave no agent to talk to";
    if (j.scenario != config.digest)
      return "its scenario differs from the world node's (digest " + j.scenario.substr(0, 32) + ", expected " +
             config.digest + "): load the same scenario file with the same --set values";
    if (j.robots.empty() && j.owners.empty() && j.stations.empty()) return "it hosts no robots, owners or stations";
    if (j.robots.size() > config.scenario_robots.size()) return "it names more robots than the scenario has";
    if (j.owners.size() > config.scenario_owners.size()) return "it names more owners than the scenario has";
    if (j.stations.size() > config.scenario_stations.size()) return "it names more stations than the scenario has";
    if (started && (!j.owners.empty() || !j.stations.empty()))
      return "the run has started: the owners and stations of a lost node run on the world node now, and a node "
             "may join only with the robots of a lost node";
    std::set<std::string> stations_seen;
    for (const auto& st : j.stations) {
      if (!config.scenario_stations.count(st)) return "station '" + st.substr(0, max_name) + "' is not in the scenario";
      if (!config.remote_stations.count(st)) return "station '" + st + "' runs on the world node";
      if (covered_stations.count(st)) return "station '" + st + "' already has a node";
      if (!stations_seen.insert(st).second) return "station '" + st + "' is named twice";
    }
    std::set<std::string> owners_seen;
    for (const auto& o : j.owners) {
      if (!config.scenario_owners.count(o)) return "owner '" + o.substr(0, max_name) + "' owns no mission of the scenario";
      if (!config.remote_owners.count(o)) return "owner '" + o + "' runs on the world node";
      if (covered_owners.count(o)) return "owner '" + o + "' already has a node";
      if (!owners_seen.insert(o).second) return "owner '" + o + "' is named twice";
    }
    std::set<std::string> seen;
    const auto lost = started ? orphans() : std::set<std::string>{};
    for (const auto& r : j.robots) {
      if (!config.scenario_robots.count(r)) return "robot '" + r.substr(0, max_name) + "' is not in the scenario";
      if (!config.remote_robots.count(r)) return "robot '" + r + "' runs on the world node";
      if (started && !lost.count(r))
        return "the run has started: a node may join it now only with the robots of a lost node, and robot '" + r +
               "' is not one";
      if (!started && covered.count(r)) return "robot '" + r + "' already has a node";
      if (!seen.insert(r).second) return "robot '" + r + "' is named twice";
    }
    return {};
  }

  proto::NodeWelcome welcome(const Node& n) const {
    proto::NodeWelcome w;
    w.journal_lease = n.lease;
    w.recorder = env->services.recorder;
    w.directory = env->services.directory;
    w.logger = env->services.logger;
    w.world = env->services.world;
    {
      std::lock_guard lock(config.shared->mutex);
      w.origin_unix_ns = config.shared->origin_unix_ns;
    }
    w.time_scale = env->run->time_scale;
    w.seed = env->run->seed;
    w.log_level = static_cast<std::uint8_t>(env->run->log_level);
    w.trace_level = static_cast<std::uint8_t>(env->run->trace_level);
    w.trace_samples = env->run->trace_samples;
    return w;
  }

  void start(caf::event_based_actor* self) {
    {
      std::lock_guard lock(config.shared->mutex);
      env = config.shared->env;
      root = config.shared->root;
    }
    started = true;
    for (auto& [name, n] : nodes) {
      n.state = "welcomed";
      n.answer.deliver(welcome(n));
      log(self, "Node " + name + " (" + n.join.host + ", pid " + std::to_string(n.join.pid) + ") hosts " +
                  hosted(n.join));
    }
    for (std::size_t i = 0; i < config.faults.size(); ++i) {
      const double wall = std::max(0.0, (config.faults[i].at - now(self)) / env->run->time_scale);
      self->delayed_send(self, std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(wall)),
                         fault_atom::value, control_token(), static_cast<std::uint32_t>(i));
      if (auto it = nodes.find(config.faults[i].node); it != nodes.end()) it->second.fault = config.faults[i].text;
    }
    listing_since = steady::now();
    check_listed(self);
  }

  // The owners start once the directory lists every welcomed node's robots (or after 10 s: a node lost
  // meanwhile will never list its robots, and the owners must not wait for it).
  void check_listed(caf::event_based_actor* self) {
    if (owners_started || ending) return;
    std::set<std::string> expected;
    for (const auto& [name, n] : nodes)
      if (n.state == "welcomed") expected.insert(n.join.robots.begin(), n.join.robots.end());
    const auto start_owners = [this, self](const std::string& why) {
      if (std::exchange(owners_started, true)) return;
      log(self, why);
      self->send(caf::actor_cast<actors::Supervisor>(root), actors::start_deferred_atom::value);
      for (const auto& [name, n] : nodes)
        if (n.state == "welcomed" && !n.join.owners.empty()) self->send(n.join.agent, proto::StartOwners{});
    };
    if (expected.empty()) return start_owners("No robots on other nodes: the owners start");
    if (steady::now() - *listing_since > std::chrono::seconds(10))
      return start_owners("Not every node's robots are in the directory after 10 s: the owners start all the same");
    self->request(env->services.directory, std::chrono::seconds(1), proto::FindRobots{})
      .then(
        [this, self, expected, start_owners](const std::vector<proto::RobotEntry>& listed) {
          std::size_t found = 0;
          for (const auto& r : listed) found += expected.count(r.name);
          if (found == expected.size()) return start_owners("Every node's robots are in the directory: the owners start");
          self->delayed_send(self, std::chrono::milliseconds(20), listed_atom::value, control_token());
        },
        [self](const caf::error&) {
          self->delayed_send(self, std::chrono::milliseconds(20), listed_atom::value, control_token());
        });
  }

  bool any_robot_left() const {
    if (config.remote_robots.size() < config.scenario_robots.size()) return true;  // the world node's own
    return std::any_of(nodes.begin(), nodes.end(),
                       [](const auto& n) { return n.second.state == "welcomed" && !n.second.join.robots.empty(); });
  }

  static proto::JournalAnswer refusal(std::string why) {
    proto::JournalAnswer a;
    a.refused = std::move(why);
    return a;
  }

  // The journal of one of the owners the node holding `lease` hosts, or why not.
  std::variant<std::shared_ptr<storage::Journal>, std::string> journal(std::uint64_t lease, const std::string& name) {
    if (!env || !env->run->journals) return std::string{"the world node keeps no journals yet"};
    const Node* holder = nullptr;
    for (const auto& [node_name, n] : nodes)
      if (n.lease == lease && lease != 0) holder = &n;
    if (!holder) return std::string{"no node holds that lease"};
    if (holder->state != "welcomed")
      return "the lease of node " + holder->join.node + " ended (" + holder->state + ")";
    const auto& owners = holder->join.owners;
    if (std::none_of(owners.begin(), owners.end(), [&](const auto& o) { return actors::owner_actor_name(o) == name; }))
      return "node " + holder->join.node + " hosts no owner whose journal is '" + name.substr(0, 2 * max_name) + "'";
    try {
      return env->run->journals->open(name);
    } catch (const std::exception& e) {
      return std::string{e.what()};
    }
  }

  proto::JournalAnswer append(const proto::JournalAppend& a) {
    auto j = journal(a.lease, a.journal);
    if (auto* why = std::get_if<std::string>(&j)) {
      spdlog::warn("a journal record was refused: {}", *why);
      return refusal(*why);
    }
    try {
      std::get<0>(j)->append(a.record, a.sync);
    } catch (const std::exception& e) {
      return refusal(e.what());
    }
    return {};
  }

  proto::JournalAnswer read(const proto::JournalRead& r) {
    auto j = journal(r.lease, r.journal);
    if (auto* why = std::get_if<std::string>(&j)) {
      spdlog::warn("a journal read was refused: {}", *why);
      return refusal(*why);
    }
    try {
      proto::JournalAnswer out;
      storage::JournalRecovery read = std::get<0>(j)->recover();
      out.records = std::move(read.records);
      out.torn = read.torn_bytes > 0 ? 1 : 0;
      for (const auto& d : read.damage) {
        out.damage.insert(out.damage.end(), {d.after, d.first, d.last, d.offset, d.bytes});
        out.damage_what.push_back(d.what);
      }
      out.kept_aside = read.kept_aside.string();
      return out;
    } catch (const storage::JournalHeaderError& e) {
      proto::JournalAnswer out = refusal(e.what());
      out.unreadable = true;
      return out;
    } catch (const std::exception& e) {
      return refusal(e.what());
    }
  }

  // A lost node's owners and stations: its lease has ended (its state is no longer welcomed), so nothing
  // it sends reaches the owners' journals; the world node's standbys start (the owners replay them).
  void take_over(caf::event_based_actor* self, const Node& n) {
    if (n.join.owners.empty() && n.join.stations.empty()) return;
    // Its stations restart afresh, as after a crash in one process: their spots went down with them.
    for (const auto& st : n.join.stations) {
      history::Event e;
      e.kind = history::Kind::actor_down;
      e.name = st;
      e.reason = "node " + n.join.node + " lost: " + n.lost_reason;
      trace(self, e);
      if (auto it = config.standby_stations.find(st); it != config.standby_stations.end()) it->second->store(false);
    }
    for (const auto& o : n.join.owners) {
      history::Event e;
      e.kind = history::Kind::actor_down;
      e.name = actors::owner_actor_name(o);
      e.reason = "node " + n.join.node + " lost: " + n.lost_reason;
      trace(self, e);
      if (auto it = config.standby.find(o); it != config.standby.end()) it->second->store(false);
    }
    self->send(caf::actor_cast<actors::Supervisor>(root), actors::release_atom::value);
    for (const auto& o : n.join.owners) {
      history::Event e;
      e.kind = history::Kind::actor_restarted;
      e.name = actors::owner_actor_name(o);
      e.detail = "taken over by the world node from its journal (node " + n.join.node + " lost)";
      trace(self, e);
    }
    for (const auto& st : n.join.stations) {
      history::Event e;
      e.kind = history::Kind::actor_restarted;
      e.name = st;
      e.detail = "taken over by the world node (node " + n.join.node + " lost)";
      trace(self, e);
    }
    if (!n.join.owners.empty())
      log(self, "The owners of node " + n.join.node + " (" + joined(n.join.owners) +
                  ") start on the world node from their journals");
    if (!n.join.stations.empty())
      log(self, "The stations of node " + n.join.node + " (" + joined(n.join.stations) + ") start on the world node");
  }

  void check_orphaned(caf::event_based_actor* self) {
    if (ending || any_robot_left()) return;
    log(self, "No node rejoined: the run ends (nodes_lost)");
    std::lock_guard lock(config.shared->mutex);
    config.shared->end_reason = "nodes_lost";
  }

  // A node that joins a started run with a lost node's robots: welcomed at once; its robots come back
  // as a restarted agent does (history actor_restarted), read their pose and battery back from the
  // world, register again and bid in the owners' next rounds.
  void rejoin(caf::event_based_actor* self, Node& n) {
    n.state = "welcomed";
    n.answer.deliver(welcome(n));
    std::string robots;
    for (const auto& r : n.join.robots) {
      robots += (robots.empty() ? "" : ", ") + r;
      history::Event e;
      e.kind = history::Kind::actor_restarted;
      e.name = r;
      e.detail = "rejoined on node " + n.join.node;
      trace(self, e);
    }
    log(self, "Node " + n.join.node + " (" + n.join.host + ", pid " + std::to_string(n.join.pid) + ") rejoined with " +
                robots);
  }

  void fire(caf::event_based_actor* self, std::size_t i, bool resume) {
    if (i >= config.faults.size() || ending) return;
    const NodeFault& f = config.faults[i];
    auto it = nodes.find(f.node);
    if (it == nodes.end()) return log(self, "Node fault '" + f.text + "': no node named " + f.node + " joined");
    Node& n = it->second;
    // A node frozen past the connection timeout is lost by now, and continues all the same: it must
    // find itself cut off.
    if (n.state != "welcomed" && !(resume && n.state == "lost")) return;
    // Only a sibling process (started by the same launcher) on this host, never a pid a peer merely claims.
    const pid_t pid = n.join.pid;
    if (n.join.host != this_host() || pid <= 1 || parent_of(pid) != getppid() || getppid() <= 1)
      return log(self, "Node fault '" + f.text + "' not sent: node " + f.node +
                         " is not a process started beside this one on this host");
    const bool cut = f.kind == NodeFault::Kind::cut;  // made by the launcher's relay at the same time: traced here
    const int sig = resume ? SIGCONT : f.kind == NodeFault::Kind::kill ? SIGKILL : SIGSTOP;
    if (!cut && ::kill(pid, sig) != 0) return log(self, "Node fault '" + f.text + "': the signal could not be sent");
    if (resume) return log(self, "Node " + f.node + (cut ? ": its link healed" : " continued (SIGCONT)"));
    n.fault_at = now(self);
    n.fault_wall = steady::now();
    history::Event e;
    e.kind = history::Kind::fault_injected;
    e.name = f.node;
    e.reason = cut ? "cut-node" : f.kind == NodeFault::Kind::kill ? "kill-node" : "stop-node";
    e.detail = f.text;
    trace(self, e);
    // Its owners are frozen with it: their bounded waits are late by as long (history/invariants.hpp).
    if (f.kind == NodeFault::Kind::stop)
      for (const auto& o : n.join.owners) {
        history::Event frozen;
        frozen.kind = history::Kind::fault_injected;
        frozen.name = actors::owner_actor_name(o);
        frozen.reason = "frozen-with-node";
        frozen.value = f.duration;
        frozen.detail = f.text;
        trace(self, frozen);
      }
    log(self, std::string{"Fault injected: "} + (cut ? "cut of the link" : f.kind == NodeFault::Kind::kill ? "SIGKILL" : "SIGSTOP") +
                " to node " + f.node + " (pid " + std::to_string(pid) + ")");
    if (f.kind != NodeFault::Kind::kill && f.duration > 0)
      self->delayed_send(self,
                         std::chrono::duration_cast<caf::timespan>(
                           std::chrono::duration<double>(f.duration / env->run->time_scale)),
                         resume_atom::value, control_token(), static_cast<std::uint32_t>(i));
  }

  void on_down(caf::event_based_actor* self, const caf::down_msg& d) {
    for (auto& [name, n] : nodes) {
      if (n.join.agent.address() != d.source) continue;
      if (n.state == "joining") {  // gone before the run started: its robots need a node again
        log(self, "Node " + name + " left before the run started (" + to_string(d.reason) + ")");
        for (const auto& r : n.join.robots) covered.erase(r);
        for (const auto& o : n.join.owners) covered_owners.erase(o);
        for (const auto& st : n.join.stations) covered_stations.erase(st);
        nodes.erase(name);
        publish_missing();
        return;
      }
      if (ending) {
        if (n.state == "welcomed") n.state = "ended";
        if (pending_ends > 0 && --pending_ends == 0) report();
        return;
      }
      if (n.state != "welcomed") return;
      n.state = "lost";
      n.lost_at = now(self);
      n.lost_reason = to_string(d.reason);
      std::string after;
      if (n.fault_wall) {
        n.detection_s = std::chrono::duration<double>(steady::now() - *n.fault_wall).count();
        char text[64];
        std::snprintf(text, sizeof text, ", %.3f s after its fault", n.detection_s);
        after = text;
      }
      if (!n.join.robots.empty())
        log(self, "Node " + name + " lost (" + n.lost_reason + after + "): its robots " + joined(n.join.robots) +
                    " are down; their missions' owners re-auction them");
      else
        log(self, "Node " + name + " lost (" + n.lost_reason + after + ")");
      for (const auto& r : n.join.robots) {
        history::Event e;
        e.kind = history::Kind::actor_down;
        e.name = r;
        e.reason = "node " + name + " lost: " + n.lost_reason;
        trace(self, e);
      }
      take_over(self, n);
      if (!any_robot_left()) {
        char text[160];
        std::snprintf(text, sizeof text, "No robot is left on any node: the run ends unless a node rejoins within %g s",
                      config.rejoin_wait);
        log(self, text);
        self->delayed_send(self, std::chrono::duration_cast<caf::timespan>(std::chrono::duration<double>(config.rejoin_wait)),
                           orphan_atom::value, control_token());
      }
      return;
    }
  }

  void end(caf::event_based_actor* self, const std::string& reason) {
    if (ending) return;
    ending = true;
    for (auto& [name, n] : nodes) {
      if (n.state == "welcomed") {
        // Its answer: what its actors received, into the run's counters (the summary's messages).
        self->request(n.join.agent, end_wait, proto::EndNode{reason})
          .then(
            [this](const proto::NodeCounts& c) {
              const std::size_t kinds = std::min(c.received.size(), actors::actor_kind_count);
              for (std::size_t k = 0; k < kinds; ++k)
                env->run->counters->received[k].fetch_add(c.received[k], std::memory_order_relaxed);
            },
            [](const caf::error&) {});
        ++pending_ends;
      } else if (n.state == "joining") {
        n.answer.deliver(refusal("the run ended before it started"));
      }
    }
    if (pending_ends == 0) return report();
    self->delayed_send(self, end_wait, end_wait_atom::value, control_token());
  }

  void report() {
    if (reported) return;
    reported = true;
    std::vector<NodeReport> out;
    for (const auto& [name, n] : nodes)
      out.push_back({name, n.join.host, n.join.pid, n.join.robots, n.join.owners, n.join.stations, n.state, n.lost_at,
                     n.lost_reason, n.fault, n.fault_at, n.detection_s});
    config.shared->reports.set_value(std::move(out));
  }
};

} // namespace

caf::actor spawn_node_hub(caf::actor_system& sys, HubConfig config) {
  auto hub = std::make_shared<Hub>();
  hub->config = std::move(config);
  hub->publish_missing();
  return sys.spawn([hub](caf::event_based_actor* self) -> caf::behavior {
    self->set_down_handler([self, hub](caf::down_msg& d) { hub->on_down(self, d); });
    // Anything else a peer sends is dropped with a line (at most 200 characters of it), never a crash.
    self->set_default_handler([](caf::scheduled_actor*, caf::message_view& x) -> caf::result<caf::message> {
      std::string text = caf::to_string(x.content());
      if (text.size() > 200) text = text.substr(0, 200) + "...";
      spdlog::warn("the hub dropped a message it does not know: {}", text);
      return caf::sec::unexpected_message;
    });
    const auto mine = [](std::uint64_t token) { return token == control_token(); };
    return {
      [self, hub](proto::JoinNode& j) {
        auto answer = self->make_response_promise();
        if (auto why = hub->check(j); !why.empty()) {
          spdlog::warn("a node was refused: {}", why);
          answer.deliver(refusal(why));
          return;
        }
        Node n;
        n.join = std::move(j);
        n.answer = answer;
        while (!n.join.owners.empty() && n.lease == 0) n.lease = fresh_token();
        self->monitor(n.join.agent);
        for (const auto& r : n.join.robots) hub->covered.insert(r);
        for (const auto& o : n.join.owners) hub->covered_owners.insert(o);
        for (const auto& st : n.join.stations) hub->covered_stations.insert(st);
        spdlog::info("node {} joined ({}), hosting {}", n.join.node, n.join.host, hosted(n.join));
        const std::string name = n.join.node;
        auto& node = hub->nodes.emplace(name, std::move(n)).first->second;
        if (hub->started) hub->rejoin(self, node);
        else hub->publish_missing();
      },
      [hub](const proto::JournalAppend& a) { return hub->append(a); },
      [hub](const proto::JournalRead& r) { return hub->read(r); },
      [self, hub, mine](start_atom, std::uint64_t token) {
        if (mine(token) && !hub->started) hub->start(self);
      },
      [self, hub, mine](end_atom, std::uint64_t token, const std::string& reason) {
        if (mine(token)) hub->end(self, reason);
      },
      [hub, mine](end_wait_atom, std::uint64_t token) {
        if (mine(token)) hub->report();
      },
      [self, hub, mine](fault_atom, std::uint64_t token, std::uint32_t i) {
        if (mine(token)) hub->fire(self, i, false);
      },
      [self, hub, mine](orphan_atom, std::uint64_t token) {
        if (mine(token)) hub->check_orphaned(self);
      },
      [self, hub, mine](listed_atom, std::uint64_t token) {
        if (mine(token)) hub->check_listed(self);
      },
      [self, hub, mine](resume_atom, std::uint64_t token, std::uint32_t i) {
        if (mine(token)) hub->fire(self, i, true);
      },
    };
  });
}

void start_hub(const caf::actor& hub) { caf::anon_send(hub, start_atom::value, control_token()); }

void end_hub(const caf::actor& hub, const std::string& end_reason) {
  caf::anon_send(hub, end_atom::value, control_token(), end_reason);
}

} // namespace hemuro::cluster
