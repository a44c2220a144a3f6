#pragma once
// The memory a run of a scenario will need, estimated from its counts before anything is built, and
// compared with what this process may use (input/machine_memory.hpp): the bound that replaces fixed
// limits on robots, stations and missions. `hemuro check` states the estimate. The coefficients are
// measured (docs/scenario-format.md, "Limits"): peak resident memory of `hemuro run` with its full
// outputs, on the empty world, 100 to 10,000 robots, 1,000 to 100,000 missions, with a margin.

#include "input/machine_memory.hpp"

#include <cstddef>
#include <string>

namespace hemuro::config {

struct RunCounts {
  std::size_t robots = 0;
  std::size_t stations = 0;
  std::size_t spots = 0;
  std::size_t missions = 0;  // after mission_rounds
};

struct MemoryEstimate {
  double bytes = 0.0;
  std::string detail;  // "60 MB + 1000 robots x 200 KB + ..."
};

MemoryEstimate estimate_memory(const RunCounts& counts);

// Why `estimate` does not fit `machine` ("" when it does).
std::string memory_problem(const MemoryEstimate& estimate, const input::MachineMemory& machine);

} // namespace hemuro::config
