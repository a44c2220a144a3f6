#pragma once
// Runs the hemuro command as a user would, in a child process: its exit code and output, on pipes or
// on a pseudo-terminal, under an address-space limit, ended (by its pid) if it runs past a deadline.

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::test {

struct CliRun {
  int exit_code = -1;          // -1 when it did not exit by itself (killed by a signal or the deadline)
  int signal = 0;              // the signal that ended it, if any
  bool timed_out = false;      // ended at the deadline: a hang
  std::string out;             // stdout (with the terminal: everything it wrote)
  std::string err;             // stderr (empty with the terminal)
  double wall_s = 0.0;         // from start to exit [s]
  long max_rss_kb = 0;         // the child's peak resident memory [KiB]
};

struct CliOptions {
  std::filesystem::path cwd;              // empty: the source folder
  bool terminal = false;                  // stdout and stderr on a pseudo-terminal
  std::size_t address_space_mb = 1024;    // 0: no limit (sanitizer builds reserve terabytes of shadow memory)
  int deadline_s = 60;                    // a hang guard, far above what any case needs
};

CliRun run_hemuro(const std::vector<std::string>& args, const CliOptions& options = {});

// Whether this build runs under a sanitizer (then address-space limits cannot be used).
bool sanitized_build();

} // namespace hemuro::test
