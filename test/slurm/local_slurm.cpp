#include "local_slurm.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace hemuro::test {

namespace {

namespace fs = std::filesystem;

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t size = sizeof address;
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  close(fd);
  return ntohs(address.sin_port);
}

bool on_path(const std::string& program) {
  for (const char* dir : {"/usr/sbin", "/usr/bin", "/sbin", "/bin"})
    if (access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string short_hostname() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  std::string s = name;
  return s.substr(0, s.find('.'));
}

bool alive(pid_t pid) { return waitpid(pid, nullptr, WNOHANG) == 0; }

} // namespace

std::string run_program(const std::vector<std::string>& argv, int* code) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  std::string out;
  char buffer[4096];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (code) *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

pid_t LocalSlurm::spawn(const std::vector<std::string>& argv, const fs::path& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  daemons_.emplace_back(argv.front(), pid);
  return pid;
}

std::string LocalSlurm::last_errors(const fs::path& log) const {
  std::ifstream in(log);
  std::string line, errors;
  while (std::getline(in, line))
    if (line.find("error") != std::string::npos || line.find("fatal") != std::string::npos ||
        line.find("Error") != std::string::npos)
      errors += (errors.empty() ? "" : " | ") + line;
  return errors.empty() ? "(nothing in " + log.string() + ")" : errors;
}

bool LocalSlurm::start(std::string& why_not) {
  for (const char* program : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "scancel"})
    if (!on_path(program)) {
      why_not = std::string{program} + " is not installed (scripts/bootstrap installs slurm-wlm and munge)";
      return false;
    }
  dir_ = fs::temp_directory_path() / ("hemuro_slurm_" + std::to_string(getpid()));
  fs::remove_all(dir_);
  for (const char* sub : {"munge", "state", "spool", "log"}) fs::create_directories(dir_ / sub);
  fs::permissions(dir_ / "munge", fs::perms::owner_all, fs::perm_options::replace);
  {
    std::random_device random;
    std::ofstream key(dir_ / "munge" / "munge.key", std::ios::binary);
    for (int i = 0; i < 1024; ++i) key.put(static_cast<char>(random() & 0xff));
  }
  fs::permissions(dir_ / "munge" / "munge.key", fs::perms::owner_read, fs::perm_options::replace);
  const std::string host = short_hostname();
  const unsigned cpus = std::max(1u, std::min(4u, std::thread::hardware_concurrency()));
  const std::string d = dir_.string();
  std::ofstream conf(dir_ / "slurm.conf");
  conf << "ClusterName=hemurotest\n"
       << "SlurmctldHost=" << host << "(127.0.0.1)\n"
       << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
       << "SlurmUser=root\nSlurmdUser=root\n"
       << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d << "/munge/munge.sock\n"
       << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
       << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
       << "SlurmctldLogFile=" << d << "/log/slurmctld.log\nSlurmdLogFile=" << d << "/log/slurmd.log\n"
       << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\n"
       << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\nMpiDefault=none\n"
       << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_Core_Memory\n"
       << "ReturnToService=2\nSlurmctldTimeout=30\nSlurmdTimeout=30\nInactiveLimit=0\nKillWait=2\nMinJobAge=600\n"
       << "NodeName=hemuro-test NodeHostname=" << host << " NodeAddr=127.0.0.1 CPUs=" << cpus
       << " RealMemory=3000 State=UNKNOWN\n"
       << "PartitionName=test Nodes=hemuro-test Default=YES MaxTime=INFINITE State=UP\n";
  conf.close();
  setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);

  spawn({"munged", "-F", "-f", "--socket=" + d + "/munge/munge.sock", "--key-file=" + d + "/munge/munge.key",
         "--pid-file=" + d + "/munge/munged.pid", "--seed-file=" + d + "/munge/munged.seed",
         "--log-file=" + d + "/log/munged.log"},
        dir_ / "log" / "munged.out");
  for (int i = 0; i < 100 && !fs::exists(dir_ / "munge" / "munge.sock"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!fs::exists(dir_ / "munge" / "munge.sock")) {
    why_not = "munged did not start: " + last_errors(dir_ / "log" / "munged.log") + " " + last_errors(dir_ / "log" / "munged.out");
    stop();
    return false;
  }
  spawn({"slurmctld", "-D", "-f", (dir_ / "slurm.conf").string()}, dir_ / "log" / "slurmctld.out");
  spawn({"slurmd", "-D", "-N", "hemuro-test", "-f", (dir_ / "slurm.conf").string()}, dir_ / "log" / "slurmd.out");
  return wait_until_idle(why_not);
}

bool LocalSlurm::wait_until_idle(std::string& why_not) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    for (const auto& [name, pid] : daemons_)
      if (!alive(pid)) {
        why_not = name + " exited at start: " + last_errors(dir_ / "log" / (name + ".log")) + " " +
                  last_errors(dir_ / "log" / (name + ".out"));
        stop();
        return false;
      }
    int code = 0;
    const auto state = run_program({"sinfo", "-h", "-N", "-o", "%t"}, &code);
    if (code == 0 && state.rfind("idle", 0) == 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  why_not = "the node did not become idle within 30 s: slurmd: " + last_errors(dir_ / "log" / "slurmd.log") +
            "; slurmctld: " + last_errors(dir_ / "log" / "slurmctld.log");
  stop();
  return false;
}

void LocalSlurm::stop() {
  if (daemons_.empty()) return;
  run_program({"scancel", "--user=root"});
  // The last started first: slurmd (and the jobs' steps under it), slurmctld, munged.
  for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) {
    const pid_t pid = it->second;
    kill(pid, SIGTERM);
    for (int i = 0; i < 50 && alive(pid); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (alive(pid)) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  daemons_.clear();
  unsetenv("SLURM_CONF");
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

} // namespace hemuro::test
