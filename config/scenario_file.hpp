#pragma once
// Reading and checking scenario files. Every problem is a ConfigError that
// names the file, the entry and what is wrong.

#include "config/scenario.hpp"

#include <map>
#include <string>

namespace hemuro::config {

// Parses `file` (following `extends:`), sets its parameters (`settings`
// override their defaults) and substitutes them, loads the model files it
// lists and checks everything that does not need the world's geometry.
Scenario load_scenario(const std::string& file, const ParameterSettings& settings = {});

// Resolves every named position (robot starts and bases, stations, spots,
// mission goals) against the scenario's own positions, then `world_positions`.
void resolve_positions(Scenario& scenario, const std::map<std::string, planning::Position>& world_positions);

} // namespace hemuro::config
