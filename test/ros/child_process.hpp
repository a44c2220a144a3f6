#pragma once
// Processes a test starts and stops itself, by pid: each in a process group of its own (a roscore's
// rosmaster and rosout go with it), ended with SIGINT, then SIGKILL if it lingers.

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace hemuro::test {

class ChildProcess {
public:
  ChildProcess() = default;
  explicit ChildProcess(const std::vector<std::string>& argv, const std::string& log_file = "/dev/null") {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      if (FILE* f = std::fopen(log_file.c_str(), "w")) {
        dup2(fileno(f), STDOUT_FILENO);
        dup2(fileno(f), STDERR_FILENO);
      }
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
    if (pid_ > 0) setpgid(pid_, pid_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  bool started() const { return pid_ > 0; }
  bool running() const {
    if (pid_ <= 0) return false;
    siginfo_t info{};
    return waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
  }

  // Until the process has exited on its own (at most `seconds`); whether it did.
  bool wait(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (running()) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  // SIGINT to the group, up to 5 s for the leader to exit, then SIGKILL to whatever is left of the
  // group while the leader, not yet reaped, still holds its id.
  void stop() {
    if (pid_ <= 0) return;
    kill(-pid_, SIGINT);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    siginfo_t info{};
    while (std::chrono::steady_clock::now() < until) {
      info.si_pid = 0;
      if (waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(-pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }

private:
  pid_t pid_ = -1;
};

} // namespace hemuro::test
