#include "input/machine_memory.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hemuro::input {

namespace {

std::string read_small(const char* path) {
  std::ifstream in(path);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str().substr(0, 1 << 16);
}

// "Key:   1234 kB" in /proc/meminfo or /proc/self/status, in bytes; 0 when absent.
std::uint64_t kb_field(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key + ":");
  if (at == std::string::npos) return 0;
  return std::strtoull(text.c_str() + at + key.size() + 1, nullptr, 10) * 1024;
}

// /proc/self/limits: "Max address space   unlimited   unlimited   bytes" (soft limit first).
std::uint64_t address_space_limit(const std::string& limits) {
  const std::size_t at = limits.find("Max address space");
  if (at == std::string::npos) return 0;
  std::istringstream line(limits.substr(at + 17, limits.find('\n', at) - at - 17));
  std::string soft;
  line >> soft;
  return soft == "unlimited" ? 0 : std::strtoull(soft.c_str(), nullptr, 10);
}

void bound(MachineMemory& m, std::uint64_t value, const char* why) {
  if (value == 0 || (m.limit != 0 && value >= m.limit)) return;
  m.limit = value;
  m.limited_by = why;
}

} // namespace

MachineMemory parse_machine_memory(const std::string& meminfo, const std::string& cgroup_max,
                                   const std::string& cgroup_current, const std::string& limits,
                                   const std::string& status) {
  MachineMemory m;
  m.total = kb_field(meminfo, "MemTotal");
  m.available = kb_field(meminfo, "MemAvailable");
  bound(m, m.total, "this machine's memory (MemTotal)");
  if (!cgroup_max.empty() && cgroup_max.rfind("max", 0) != 0) {
    const std::uint64_t max = std::strtoull(cgroup_max.c_str(), nullptr, 10);
    const std::uint64_t used = std::strtoull(cgroup_current.c_str(), nullptr, 10);
    if (max > used) bound(m, max - used, "the cgroup's memory.max, less what its processes use");
  }
  if (const std::uint64_t as = address_space_limit(limits)) {
    const std::uint64_t mapped = kb_field(status, "VmSize");
    bound(m, as > mapped ? as - mapped : 1, "the address-space limit (ulimit -v), less what this process has mapped");
  }
  return m;
}

MachineMemory machine_memory() {
  return parse_machine_memory(read_small("/proc/meminfo"), read_small("/sys/fs/cgroup/memory.max"),
                              read_small("/sys/fs/cgroup/memory.current"), read_small("/proc/self/limits"),
                              read_small("/proc/self/status"));
}

std::string show_bytes(double bytes) {
  static const char* const units[] = {"bytes", "KB", "MB", "GB", "TB", "PB"};
  int unit = 0;
  while (bytes >= 1024.0 && unit < 5) {
    bytes /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, units[unit]);
  return text;
}

} // namespace hemuro::input
