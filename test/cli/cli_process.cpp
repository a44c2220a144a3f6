#include "cli_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace hemuro::test {

namespace {

[[noreturn]] void exec_child(const std::vector<std::string>& args, const CliOptions& options) {
  const std::filesystem::path cwd = options.cwd.empty() ? std::filesystem::path(HEMURO_SOURCE_DIR) : options.cwd;
  if (chdir(cwd.c_str()) != 0) _exit(125);
  if (options.address_space_mb > 0) {
    const rlim_t bytes = static_cast<rlim_t>(options.address_space_mb) << 20;
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_AS, &limit);
  }
  std::vector<char*> argv;
  std::string program = HEMURO_CLI;
  argv.push_back(program.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(program.c_str(), argv.data());
  _exit(126);
}

// Reads every fd until all are closed or the deadline passes (then `fds` keeps the open ones).
bool drain(std::vector<std::pair<int, std::string*>>& fds, std::chrono::steady_clock::time_point deadline) {
  while (!fds.empty()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    std::vector<pollfd> polls;
    for (const auto& [fd, sink] : fds) polls.push_back({fd, POLLIN, 0});
    if (poll(polls.data(), polls.size(), static_cast<int>(std::min<long long>(left.count(), 1000))) < 0) continue;
    for (std::size_t i = polls.size(); i-- > 0;) {
      if (!polls[i].revents) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].first, buffer, sizeof buffer);
      if (n > 0) {
        fds[i].second->append(buffer, static_cast<std::size_t>(n));
      } else {  // EOF, or EIO once the terminal's other side is closed
        close(fds[i].first);
        fds.erase(fds.begin() + static_cast<std::ptrdiff_t>(i));
      }
    }
  }
  return true;
}

} // namespace

bool sanitized_build() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(undefined_behavior_sanitizer)
  return true;
#else
  return false;
#endif
#else
  return false;
#endif
}

CliRun run_hemuro(const std::vector<std::string>& args, const CliOptions& given) {
  CliOptions options = given;
  if (sanitized_build()) options.address_space_mb = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::seconds(options.deadline_s);
  CliRun run;
  pid_t pid;
  std::vector<std::pair<int, std::string*>> fds;
  if (options.terminal) {
    int master = -1;
    pid = forkpty(&master, nullptr, nullptr, nullptr);
    if (pid < 0) throw std::runtime_error("forkpty failed");
    if (pid == 0) exec_child(args, options);
    fds.emplace_back(master, &run.out);
  } else {
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
    pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      dup2(out[1], STDOUT_FILENO);
      dup2(err[1], STDERR_FILENO);
      close(out[0]), close(out[1]), close(err[0]), close(err[1]);
      exec_child(args, options);
    }
    close(out[1]), close(err[1]);
    fds.emplace_back(out[0], &run.out);
    fds.emplace_back(err[0], &run.err);
  }
  if (!drain(fds, deadline)) {
    run.timed_out = true;
    kill(pid, SIGKILL);
    for (const auto& [fd, sink] : fds) close(fd);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.max_rss_kb = usage.ru_maxrss;
  if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  return run;
}

} // namespace hemuro::test
