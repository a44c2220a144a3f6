#pragma once
// Scenario parameters on the command line: --set name=value.

#include "cli/commands.hpp"
#include "config/parameters.hpp"
#include "config/scenario.hpp"

#include <string>
#include <vector>

namespace hemuro::cli {

// Throws std::invalid_argument for a malformed or repeated setting.
config::ParameterSettings parse_settings(const Settings& settings);

// `robots=2 rounds=1 ...`, in declaration order: the parameters in effect.
std::string parameter_line(const std::vector<config::Parameter>& parameters);

// Logs each of the scenario's warnings; with `strict`, throws the first as the error it is.
void report_scenario_warnings(const config::Scenario& scenario, bool strict);
// With `strict`, throws the first of the scenario's warnings as the error it is (check prints them itself).
void refuse_warnings_if_strict(const config::Scenario& scenario, bool strict);

} // namespace hemuro::cli
