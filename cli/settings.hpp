#pragma once
// Scenario parameters on the command line: --set name=value.

#include "cli/commands.hpp"
#include "config/parameters.hpp"

#include <string>
#include <vector>

namespace hemuro::cli {

// Throws std::invalid_argument for a malformed or repeated setting.
config::ParameterSettings parse_settings(const Settings& settings);

// `robots=2 rounds=1 ...`, in declaration order.
std::string parameter_line(const std::vector<config::Parameter>& parameters);

} // namespace hemuro::cli
