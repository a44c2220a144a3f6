#pragma once
// The limits every reader of a file that may be hostile inherits: scenario, model and waypoints
// files (docs/scenario-format.md, "Limits"). Loaders that need other limits pass their own.

#include <cstdint>

namespace hemuro::input {

struct YamlLimits {
  std::uintmax_t max_bytes = 2u << 20;        // the file's size [bytes]
  std::uintmax_t max_look_ahead = 64u << 10;  // [bytes] the parser may read past its last event: the
                                              // longest value, or flow list or map opening another
                                              // (yaml-cpp holds ~250 bytes of tokens per byte of it)
  int max_depth = 32;                         // maps and lists nested in each other
  std::uint64_t max_nodes = 250'000;          // keys, values and items; an alias counts as the nodes it repeats
};

} // namespace hemuro::input
