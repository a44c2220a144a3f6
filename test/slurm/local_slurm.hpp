#pragma once
// A real single-node Slurm cluster on this machine, from Debian's packages (slurm-wlm, munge), for the
// tests of `hemuro batch --slurm`: munged, slurmctld and slurmd in the foreground as children of the
// test process, on loopback ports that were free, configured in a temporary folder of their own
// (slurm.conf, the munge key, state and spool folders, pid files, logs). SLURM_CONF is set for the
// test process, so that hemuro and its sbatch and squeue find the cluster. The daemons die with the
// test process (PR_SET_PDEATHSIG) and are stopped by their pids in stop(), whatever happened.

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace hemuro::test {

class LocalSlurm {
public:
  // Starts the daemons and waits (at most 30 s) for the node to be idle. `why_not` says why not, in
  // the daemon's own words, where this machine cannot run them (the packages are missing, slurmd
  // exits at start); then nothing is left running.
  bool start(std::string& why_not);
  void stop();
  ~LocalSlurm() { stop(); }

  const std::filesystem::path& dir() const { return dir_; }

private:
  pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log);
  bool wait_until_idle(std::string& why_not);
  std::string last_errors(const std::filesystem::path& log) const;

  std::filesystem::path dir_;
  std::vector<std::pair<std::string, pid_t>> daemons_;  // in the order started
};

// Runs a program (found on PATH), returns what it printed (stdout and stderr); exit code in `code`.
std::string run_program(const std::vector<std::string>& argv, int* code = nullptr);

} // namespace hemuro::test
