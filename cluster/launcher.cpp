#include "cluster/launcher.hpp"

#include "cluster/relay.hpp"
#include "runtime/interrupt.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <thread>

namespace hemuro::cluster {

namespace {

using wall = std::chrono::steady_clock;

struct Child {
  pid_t pid = 0;
  std::string name;
  bool reaped = false;
  int status = 0;
};

pid_t start(const std::filesystem::path& program, const std::vector<std::string>& args, bool quiet) {
  std::vector<std::string> copy = args;
  std::string path = program.string();
  std::vector<char*> argv{path.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a node process (fork failed)");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(125);  // the launcher died before the line above
    if (quiet) {
      const int null = open("/dev/null", O_WRONLY);
      if (null >= 0) dup2(null, STDOUT_FILENO);
    }
    execv(path.c_str(), argv.data());
    _exit(126);
  }
  return pid;
}

// Reaps the child if it has exited; true when it has.
bool exited(Child& c) {
  if (c.reaped) return true;
  int status = 0;
  const pid_t r = waitpid(c.pid, &status, WNOHANG);
  if (r == c.pid) {
    c.reaped = true;
    c.status = status;
  }
  return c.reaped;
}

void end(Child& c) {
  if (exited(c)) return;
  kill(c.pid, SIGCONT);
  kill(c.pid, SIGTERM);
  const auto deadline = wall::now() + std::chrono::seconds(2);
  while (!exited(c) && wall::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (exited(c)) return;
  kill(c.pid, SIGKILL);
  waitpid(c.pid, &c.status, 0);
  c.reaped = true;
}

// Whether the child is stopped (SIGSTOP): state T in /proc.
bool stopped(const Child& c) {
  std::ifstream in("/proc/" + std::to_string(c.pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] == 'T';
}

// The clock's origin the world node appends to its port file when the run starts (ns since the epoch).
std::optional<std::int64_t> origin_in(const std::filesystem::path& port_file) {
  std::ifstream in(port_file);
  std::string word;
  std::int64_t origin = 0;
  while (in >> word)
    if (word == "started" && in >> origin) return origin;
  return std::nullopt;
}

// When simulated time `t` is, on this process's steady clock.
wall::time_point when(std::int64_t origin, double t, double factor) {
  const auto at = std::chrono::system_clock::time_point(std::chrono::nanoseconds(origin)) +
                  std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(t / factor));
  return wall::now() + std::chrono::duration_cast<wall::duration>(at - std::chrono::system_clock::now());
}

struct Cut {
  CutReport report;
  std::size_t link = 0;
  wall::time_point at, heal_at, made_at;
  std::optional<Child> rejoin;
  int tries = 0;
  wall::time_point next_try;
};

constexpr int rejoin_tries = 20;
constexpr auto rejoin_retry = std::chrono::milliseconds(500);

std::string ended_how(const Child& c) {
  if (WIFEXITED(c.status)) return "exited with code " + std::to_string(WEXITSTATUS(c.status));
  if (WIFSIGNALED(c.status)) return "was ended by signal " + std::to_string(WTERMSIG(c.status));
  return "ended";
}

std::vector<std::string> join_args(const LocalRunPlan& plan, std::uint16_t port, std::size_t i, const std::string& name) {
  std::string list;
  for (const auto& r : plan.robots[i]) list += (list.empty() ? "" : ",") + r;
  std::vector<std::string> args{"node", plan.scenario, "--join", "127.0.0.1:" + std::to_string(port), "--name", name,
                                "--robots", list};
  args.insert(args.end(), plan.common.begin(), plan.common.end());
  return args;
}

// One step of a cut: made, healed, its node's end seen, its robots' rejoin started or retried.
void step(Cut& c, const LocalRunPlan& plan, LinkRelay& relay, Child& node) {
  const auto now = wall::now();
  if (!c.report.made && now >= c.at) {
    relay.cut(c.link);
    c.report.made = true;
    c.made_at = now;
  }
  if (!c.report.made) return;
  if (c.report.node_ended_s < 0 && exited(node)) {
    c.report.node_ended_s = std::chrono::duration<double>(now - c.made_at).count();
    c.report.node_exit = WIFEXITED(node.status) ? WEXITSTATUS(node.status) : -1;
  }
  if (c.report.cut.duration > 0 && !c.report.healed && now >= c.heal_at) {
    relay.heal(c.link);
    c.report.healed = true;
  }
  if (!c.report.healed || c.report.node_exit != 4) return;
  // Refused (exit 1) while the hub has not yet seen the node lost: tried again.
  if (c.rejoin && exited(*c.rejoin)) {
    const bool refused = WIFEXITED(c.rejoin->status) && WEXITSTATUS(c.rejoin->status) == 1;
    if (!refused || c.tries >= rejoin_tries) return;
    c.rejoin.reset();
    c.next_try = now + rejoin_retry;
  }
  if (c.rejoin || now < c.next_try) return;
  const std::string name = robots_node_name(c.link) + "b";
  c.rejoin = Child{start(plan.program, join_args(plan, relay.port(c.link), c.link, name), plan.quiet), name};
  ++c.tries;
  c.report.rejoined = name;
}

} // namespace

std::string robots_node_name(std::size_t index) { return "node" + std::to_string(index + 1); }

LocalRunEnd run_local_nodes(const LocalRunPlan& plan) {
  std::vector<Child> children;
  std::vector<Cut> cuts;
  const auto end_all = [&children, &cuts] {
    for (auto& c : children) end(c);
    for (auto& c : cuts)
      if (c.rejoin) end(*c.rejoin);
  };
  std::filesystem::remove(plan.port_file);
  std::vector<std::string> world_args{"node", plan.scenario, "--listen", "127.0.0.1:0", "--port-file",
                                      plan.port_file.string(), "--relayed"};
  world_args.insert(world_args.end(), plan.common.begin(), plan.common.end());
  world_args.insert(world_args.end(), plan.world.begin(), plan.world.end());
  children.push_back({start(plan.program, world_args, plan.quiet), "world"});

  // The world node's port, once it listens.
  int port = 0;
  const auto deadline = wall::now() + std::chrono::duration_cast<wall::duration>(
                                        std::chrono::duration<double>(plan.start_timeout));
  while (port <= 0) {
    if (exited(children[0])) {
      const Child& w = children[0];
      return {WIFEXITED(w.status) ? WEXITSTATUS(w.status) : 1, "the world node " + ended_how(w) + " before it listened", {}};
    }
    if (wall::now() >= deadline) {
      end_all();
      return {1, "the world node did not listen within " + std::to_string(static_cast<int>(plan.start_timeout)) + " s", {}};
    }
    std::ifstream in(plan.port_file);
    if (!(in >> port)) port = 0;
    if (port <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::optional<LinkRelay> relay;
  try {
    relay.emplace(static_cast<std::uint16_t>(port), plan.robots.size());
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
      children.push_back(
        {start(plan.program, join_args(plan, relay->port(i), i, robots_node_name(i)), plan.quiet), robots_node_name(i)});
    // The owners and stations nodes join the world node's port directly (they are not cut).
    const auto start_role_node = [&](std::string_view name, const char* flag, const std::vector<std::string>& hosted) {
      if (hosted.empty()) return;
      std::string list;
      for (const auto& h : hosted) list += (list.empty() ? "" : ",") + h;
      std::vector<std::string> args{"node", plan.scenario, "--join", "127.0.0.1:" + std::to_string(port), "--name",
                                    std::string{name}, flag, list};
      args.insert(args.end(), plan.common.begin(), plan.common.end());
      children.push_back({start(plan.program, args, plan.quiet), std::string{name}});
    };
    start_role_node(owners_node_name, "--owners", plan.owners);
    start_role_node(stations_node_name, "--stations", plan.stations);
  } catch (...) {
    end_all();
    throw;
  }
  for (const auto& f : plan.cuts)
    for (std::size_t i = 0; i < plan.robots.size(); ++i)
      if (f.kind == NodeFault::Kind::cut && f.node == robots_node_name(i)) {
        Cut& c = cuts.emplace_back();
        c.report.cut = f;
        c.link = i;
      }

  // The world node's exit ends the run; robots nodes that end earlier (killed by a node fault) are reaped.
  std::optional<std::int64_t> origin;
  const auto started = wall::now();
  bool told_to_stop = false;
  std::string stopped_why;
  while (!exited(children[0])) {
    const bool past_limit = plan.wall_limit > 0 && wall::now() - started > std::chrono::duration<double>(plan.wall_limit);
    if (!told_to_stop && (runtime::interrupt_requested() || past_limit)) {
      told_to_stop = true;
      if (past_limit) {
        char text[96];
        std::snprintf(text, sizeof text, "the run did not end within its wall limit of %.0f s: stopped", plan.wall_limit);
        stopped_why = text;
      }
      kill(children[0].pid, SIGCONT);
      kill(children[0].pid, SIGTERM);  // it ends its run as interrupted, writes its outputs and tells its nodes
    }
    if (told_to_stop && past_limit && wall::now() - started > std::chrono::duration<double>(plan.wall_limit + 60.0)) {
      kill(children[0].pid, SIGKILL);  // it did not end in a minute after it was told
      break;
    }
    for (std::size_t i = 1; i < children.size(); ++i) exited(children[i]);
    if (!origin && !cuts.empty() && (origin = origin_in(plan.port_file)))
      for (auto& c : cuts) {
        c.at = when(*origin, c.report.cut.at, plan.time_scale);
        c.heal_at = when(*origin, c.report.cut.at + c.report.cut.duration, plan.time_scale);
      }
    if (origin)
      for (auto& c : cuts) step(c, plan, *relay, children[c.link + 1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(cuts.empty() ? 50 : 10));
  }
  const auto grace = wall::now() + std::chrono::seconds(5);
  std::vector<Child*> robots_nodes;
  for (std::size_t i = 1; i < children.size(); ++i) robots_nodes.push_back(&children[i]);
  for (auto& c : cuts)
    if (c.rejoin) robots_nodes.push_back(&*c.rejoin);
  for (Child* c : robots_nodes)  // a stopped node cannot end by itself: no grace for it
    while (!exited(*c) && !stopped(*c) && wall::now() < grace) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  end_all();
  relay.reset();
  std::filesystem::remove(plan.port_file);
  LocalRunEnd result;
  for (auto& c : cuts) {
    // A rejoin the hub refused every time took nothing back.
    if (c.rejoin && WIFEXITED(c.rejoin->status) && WEXITSTATUS(c.rejoin->status) == 1) c.report.rejoined.clear();
    result.cuts.push_back(c.report);
  }
  const Child& w = children[0];
  result.message = stopped_why;
  if (WIFEXITED(w.status)) {
    result.exit_code = WEXITSTATUS(w.status);
  } else {
    result.exit_code = 4;
    result.message = "the world node (pid " + std::to_string(w.pid) + ") " + ended_how(w) +
                     ": the run ended without its outputs";
  }
  return result;
}

} // namespace hemuro::cluster
