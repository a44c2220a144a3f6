#include "config/memory_estimate.hpp"

namespace hemuro::config {

namespace {

// [bytes] fitted to bench_scale's user cases (peak RSS of `hemuro run` with its full outputs: 100 x 1,000
// 75 MB, 1,000 x 1,000 115 MB, 1,000 x 10,000 454 MB, 3,000 x 30,000 1,653 MB), then rounded up so that
// each is above what was measured (120, 160, 627 and 1,751 MB): a mission's history grows with the run.
constexpr double base_bytes = 64.0 * (1 << 20);    // the process, its libraries, an empty run
constexpr double robot_bytes = 96.0 * (1 << 10);   // its agent and modules, directory entry, body, journal, history
constexpr double mission_bytes = 48.0 * (1 << 10); // its spec, book entry, offers, history and outputs
constexpr double station_bytes = 32.0 * (1 << 10);
constexpr double spot_bytes = 16.0 * (1 << 10);

std::string times(std::size_t n, const char* what, double each) {
  return " + " + std::to_string(n) + " " + what + " x " + input::show_bytes(each);
}

} // namespace

MemoryEstimate estimate_memory(const RunCounts& c) {
  MemoryEstimate e;
  e.bytes = base_bytes + static_cast<double>(c.robots) * robot_bytes + static_cast<double>(c.missions) * mission_bytes +
            static_cast<double>(c.stations) * station_bytes + static_cast<double>(c.spots) * spot_bytes;
  e.detail = input::show_bytes(base_bytes) + times(c.robots, "robots", robot_bytes) +
             times(c.missions, "missions", mission_bytes) + times(c.stations, "stations", station_bytes) +
             times(c.spots, "spots", spot_bytes);
  return e;
}

std::string memory_problem(const MemoryEstimate& e, const input::MachineMemory& m) {
  if (m.limit == 0 || e.bytes <= static_cast<double>(m.limit)) return "";
  return "a run would need about " + input::show_bytes(e.bytes) + " (" + e.detail + "), more than the " +
         input::show_bytes(static_cast<double>(m.limit)) + " this process may use (" + m.limited_by + ")";
}

} // namespace hemuro::config
