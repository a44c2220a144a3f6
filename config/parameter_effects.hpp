#pragma once
// Whether a scenario's parameters and entries take effect once its files are layered (`extends:`):
// a parameter that no entry of the resolved scenario uses does nothing, whether the command line set
// it or not (an extending file that replaces a section drops the base's uses of parameters there),
// and an extending file's own robots can be cut by the base's robot_count (a parameter, often).
// Each finding is a warning (a ConfigError not thrown; --strict throws it).

#include "config/config_error.hpp"
#include "config/parameters.hpp"
#include "config/yaml_entry.hpp"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace hemuro::config {

// One file of the chain, base first, with its own top-level sections.
struct Layer {
  std::string file;
  std::map<std::string, Entry> sections;
};

// Sets Parameter::in_effect: used by an entry (`used`), or a choice whose chosen option sets a
// parameter that takes effect and that the command line leaves to it.
void mark_parameters_in_effect(std::vector<Parameter>& parameters, const std::set<std::string>& used);

// A warning per parameter not in effect, naming it, how it was set and what took its uses away.
std::vector<ConfigError> unused_parameter_warnings(const std::vector<Parameter>& parameters, const std::vector<Layer>& layers,
                                                   const std::map<std::string, Entry>& resolved);

// Entries of a later file that an earlier file's entries cut: its robots by robot_count, its missions
// repeated by mission_rounds. `counts` are robot_count and mission_rounds as read; `references` the
// parameters each resolved section used before substitution.
std::vector<ConfigError> override_warnings(const std::map<std::string, Entry>& resolved,
                                           const std::map<std::string, std::set<std::string>>& references,
                                           const std::vector<Parameter>& parameters, std::size_t robots_listed,
                                           long long robot_count, std::size_t missions_listed, long long rounds);

} // namespace hemuro::config
