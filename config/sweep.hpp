#pragma once
// A batch sweep: which scenarios run, with which parameter values and seeds.
// From `hemuro batch` options (--sweep name=v1,v2, --seeds 1-5) or a sweep
// file (docs/scenario-format.md, "Sweep files"). Every combination of the
// values of every axis runs once per seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::config {

struct SweepAxis {
  std::string name;                 // a parameter of the scenario
  std::vector<std::string> values;  // in the order given
};

// What a run is expected to cost, relative to the others (`cost:` in a sweep file), for
// balancing shards (runtime/shards.hpp): `factor` times the product of the values of the
// swept parameters named in `by` (each must be swept, with numbers as values).
struct SweepCost {
  double factor = 1.0;
  std::vector<std::string> by;
};

struct SweepGroup {
  std::string scenario;             // scenario file
  std::vector<SweepAxis> axes;      // this group's own axes
  std::optional<SweepCost> cost;    // none: the sweep's
};

struct Sweep {
  std::vector<SweepGroup> groups;
  std::vector<SweepAxis> axes;           // applied to every group, after its own
  std::vector<std::uint64_t> seeds;      // empty: each run with its scenario's seed
  std::optional<SweepCost> cost;         // of the groups without their own; none: every run costs 1
};

// `name=v1,v2,...`. Throws std::invalid_argument naming the text.
SweepAxis parse_sweep_axis(const std::string& text);

// `1-5`, `3`, `1,4,9`, `1-3,7`. Throws std::invalid_argument naming the text.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

// Reads a sweep file; scenario paths are relative to it. Throws ConfigError
// naming the file, the line and the entry.
Sweep load_sweep_file(const std::string& file);

} // namespace hemuro::config
