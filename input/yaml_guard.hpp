#pragma once
// The checks of yaml_file.hpp on YAML's events (YAML::Parser::HandleNextDocument), before any node is
// built. Throws InputError naming the file and the line.

#include "input/limits.hpp"

#include <string>

namespace hemuro::input {

void check_yaml_events(const std::string& text, const std::string& file, const YamlLimits& limits);

} // namespace hemuro::input
