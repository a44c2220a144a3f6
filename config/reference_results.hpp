#pragma once
// Results published elsewhere for configurations of a scenario (the thesis's
// Tables 14 and 15), shown beside ours in reports and docs/results.md.

#include "config/parameters.hpp"

#include <map>
#include <string>
#include <vector>

namespace hemuro::config {

struct ReferenceResult {
  std::map<std::string, std::string> when;  // parameter -> value (canonical); every one must match
  double makespan_s = 0.0;                  // [s]
  std::string source;                       // e.g. "thesis Table 14 #1"
};

// Reads a `references:` section against the scenario's parameters. Throws ConfigError naming the entry.
std::vector<ReferenceResult> read_references(const Entry& section, const std::vector<Parameter>& parameters);

// The first reference whose `when` matches the parameters' values; null when none does.
const ReferenceResult* matching_reference(const std::vector<ReferenceResult>& references,
                                          const std::vector<Parameter>& parameters);

} // namespace hemuro::config
