#pragma once
// What a node may be told to host (--robots, --owners, --stations): the scenario's names of each, and
// the check that every name given is one of them (the world node's and a joining node's flags alike).

#include "config/scenario.hpp"
#include "runtime/run_actors.hpp"

#include <set>
#include <stdexcept>
#include <string>

namespace hemuro::cluster {

struct ScenarioRoles {
  std::set<std::string> robots, owners, stations;
};

inline ScenarioRoles scenario_roles(const config::Scenario& scenario) {
  ScenarioRoles roles;
  for (const auto& r : scenario.robots) roles.robots.insert(r.name);
  for (const auto& o : runtime::owner_names(scenario)) roles.owners.insert(o);
  for (const auto& st : scenario.stations) roles.stations.insert(st.name);
  return roles;
}

// Throws std::invalid_argument naming the flag and the first name not in `known`.
template <class Names>
void check_role_names(const char* flag, const Names& names, const std::set<std::string>& known, const char* unknown) {
  for (const auto& n : names)
    if (!known.count(n)) throw std::invalid_argument(std::string{flag} + ": '" + n + "' " + unknown);
}

// The checks of a node's --robots, --owners and --stations against the scenario.
template <class Robots, class Owners, class Stations>
void check_roles(const ScenarioRoles& roles, const Robots& robots, const Owners& owners, const Stations& stations) {
  check_role_names("--robots", robots, roles.robots, "is not a robot of the scenario");
  check_role_names("--owners", owners, roles.owners, "owns no mission of the scenario");
  check_role_names("--stations", stations, roles.stations, "is not a station of the scenario");
}

} // namespace hemuro::cluster
