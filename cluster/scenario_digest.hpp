#pragma once
// What two nodes compare before they share a run: a digest of the scenario as each loaded it (its name,
// the robots with their models, starts and batteries, the stations, the missions with their owners,
// tasks, goals and times, the auction's timings). Two nodes that read different files, or the same file
// with different --set values, get different digests, and the world node refuses the joiner.

#include "config/scenario.hpp"

#include <string>

namespace hemuro::cluster {

// 16 hex digits (FNV-1a, 64 bits), the same on every host and build.
std::string scenario_digest(const config::Scenario& scenario);

} // namespace hemuro::cluster
