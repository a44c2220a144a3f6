#pragma once
// A scenario's name names its output folder (out/<name>): it must be one safe folder name, so that
// no scenario writes outside the output folder.

#include <optional>
#include <string>

namespace hemuro::config {

// Why `name` is not a safe folder name (letters, digits, '.', '_' and '-', not starting with '.',
// at most limits::max_name_bytes), or nothing.
std::optional<std::string> unsafe_scenario_name(const std::string& name);

// The default name, from the file's stem: every other character becomes '_'.
std::string scenario_name_from(const std::string& file);

} // namespace hemuro::config
