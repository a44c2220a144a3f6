#include "cluster/launcher.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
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

std::string ended_how(const Child& c) {
  if (WIFEXITED(c.status)) return "exited with code " + std::to_string(WEXITSTATUS(c.status));
  if (WIFSIGNALED(c.status)) return "was ended by signal " + std::to_string(WTERMSIG(c.status));
  return "ended";
}

} // namespace

std::string robots_node_name(std::size_t index) { return "node" + std::to_string(index + 1); }

LocalRunEnd run_local_nodes(const LocalRunPlan& plan) {
  std::vector<Child> children;
  const auto end_all = [&children] {
    for (auto& c : children) end(c);
  };
  std::filesystem::remove(plan.port_file);
  std::vector<std::string> world_args{"node", plan.scenario, "--listen", "127.0.0.1:0", "--port-file",
                                      plan.port_file.string()};
  world_args.insert(world_args.end(), plan.common.begin(), plan.common.end());
  world_args.insert(world_args.end(), plan.world.begin(), plan.world.end());
  children.push_back({start(plan.program, world_args, plan.quiet), "world"});

  // The world node's port, once it listens.
  std::string port;
  const auto deadline = wall::now() + std::chrono::duration_cast<wall::duration>(
                                        std::chrono::duration<double>(plan.start_timeout));
  while (port.empty()) {
    if (exited(children[0])) {
      const Child& w = children[0];
      return {WIFEXITED(w.status) ? WEXITSTATUS(w.status) : 1, "the world node " + ended_how(w) + " before it listened"};
    }
    if (wall::now() >= deadline) {
      end_all();
      return {1, "the world node did not listen within " + std::to_string(static_cast<int>(plan.start_timeout)) + " s"};
    }
    std::ifstream in(plan.port_file);
    if (!(in >> port)) port.clear();
    if (port.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  try {
    for (std::size_t i = 0; i < plan.robots.size(); ++i) {
      std::string list;
      for (const auto& r : plan.robots[i]) list += (list.empty() ? "" : ",") + r;
      std::vector<std::string> args{"node", plan.scenario, "--join", "127.0.0.1:" + port, "--name",
                                    robots_node_name(i), "--robots", list};
      args.insert(args.end(), plan.common.begin(), plan.common.end());
      children.push_back({start(plan.program, args, plan.quiet), robots_node_name(i)});
    }
    if (!plan.owners.empty()) {
      std::string list;
      for (const auto& o : plan.owners) list += (list.empty() ? "" : ",") + o;
      std::vector<std::string> args{"node", plan.scenario, "--join", "127.0.0.1:" + port, "--name",
                                    std::string{owners_node_name}, "--owners", list};
      args.insert(args.end(), plan.common.begin(), plan.common.end());
      children.push_back({start(plan.program, args, plan.quiet), std::string{owners_node_name}});
    }
  } catch (...) {
    end_all();
    throw;
  }

  // The world node's exit ends the run; robots nodes that end earlier (killed by a node fault) are reaped.
  while (!exited(children[0])) {
    for (std::size_t i = 1; i < children.size(); ++i) exited(children[i]);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto grace = wall::now() + std::chrono::seconds(5);
  for (std::size_t i = 1; i < children.size(); ++i)  // a stopped node cannot end by itself: no grace for it
    while (!exited(children[i]) && !stopped(children[i]) && wall::now() < grace)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  end_all();
  std::filesystem::remove(plan.port_file);
  const Child& w = children[0];
  if (WIFEXITED(w.status)) return {WEXITSTATUS(w.status), ""};
  return {4, "the world node (pid " + std::to_string(w.pid) + ") " + ended_how(w) +
               ": the run ended without its outputs"};
}

} // namespace hemuro::cluster
