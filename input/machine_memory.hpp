#pragma once
// How much memory this process may use, as Linux tells it: the machine's memory (/proc/meminfo), a
// cgroup's memory.max (containers, Slurm jobs), and the address-space limit (ulimit -v, from
// /proc/self/limits) less what the process has mapped already. The readers of hostile files and the
// scenario's memory estimate are bounded by the smallest.

#include <cstdint>
#include <string>

namespace hemuro::input {

struct MachineMemory {
  std::uint64_t total = 0;      // [bytes] MemTotal; 0: unknown
  std::uint64_t available = 0;  // [bytes] MemAvailable: free now, for other processes too; 0: unknown
  std::uint64_t limit = 0;      // [bytes] what this process may use at most; 0: unknown (no bound)
  std::string limited_by;       // what sets `limit`: "this machine's memory (MemTotal)", ...
};

// The texts of /proc/meminfo, /sys/fs/cgroup/memory.max and memory.current, /proc/self/limits and
// /proc/self/status (VmSize), any of them empty when absent.
MachineMemory parse_machine_memory(const std::string& meminfo, const std::string& cgroup_max,
                                   const std::string& cgroup_current, const std::string& limits,
                                   const std::string& status);

// This process's, read now.
MachineMemory machine_memory();

// 1.2 GB, 340 MB, 12 KB (powers of 1024).
std::string show_bytes(double bytes);

} // namespace hemuro::input
