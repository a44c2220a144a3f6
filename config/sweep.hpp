#pragma once
// A batch sweep: which scenarios run, with which parameter values and seeds.
// From `hemuro batch` options (--sweep name=v1,v2, --seeds 1-5) or a sweep
// file (docs/scenario-format.md, "Sweep files"). Every combination of the
// values of every axis runs once per seed.

#include <cstdint>
#include <string>
#include <vector>

namespace hemuro::config {

struct SweepAxis {
  std::string name;                 // a parameter of the scenario
  std::vector<std::string> values;  // in the order given
};

struct SweepGroup {
  std::string scenario;             // scenario file
  std::vector<SweepAxis> axes;      // this group's own axes
};

struct Sweep {
  std::vector<SweepGroup> groups;
  std::vector<SweepAxis> axes;           // applied to every group, after its own
  std::vector<std::uint64_t> seeds;      // empty: each run with its scenario's seed
};

// `name=v1,v2,...`. Throws std::invalid_argument naming the text.
SweepAxis parse_sweep_axis(const std::string& text);

// `1-5`, `3`, `1,4,9`, `1-3,7`. Throws std::invalid_argument naming the text.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

// Reads a sweep file; scenario paths are relative to it. Throws ConfigError
// naming the file, the line and the entry.
Sweep load_sweep_file(const std::string& file);

} // namespace hemuro::config
