#pragma once
// The limits every reader of a file that may be hostile inherits: scenario, model and waypoints
// files (docs/scenario-format.md, "Limits"). Loaders that need other limits pass their own. Sizes are
// bounded by the memory this process may use (machine_memory.hpp), not by fixed counts: a file may be
// as large as a quarter of it, and its nodes, built, must fit in it.

#include <cstdint>

namespace hemuro::input {

struct YamlLimits {
  std::uintmax_t max_bytes = 0;               // the file's size [bytes]; 0: a quarter of the memory this process may use
  std::uintmax_t max_look_ahead = 64u << 10;  // [bytes] the parser may read past its last event: the
                                              // longest value, or flow list or map opening another
                                              // (yaml-cpp holds ~250 bytes of tokens per byte of it)
  int max_depth = 32;                         // maps and lists nested in each other
  // Keys, values and items, an alias counting as the nodes it repeats: at most max_nodes, or
  // nodes_per_byte for each byte of the file when that is more, so that aliases cannot make much more
  // of a file than it holds.
  std::uint64_t max_nodes = 250'000;
  std::uint64_t nodes_per_byte = 1;
  // What a node takes once built (yaml-cpp: about 450 bytes, measured on a 12 MB scenario of 1.9 million
  // nodes in 850 MB): the file's nodes times this must fit the memory this process may use.
  std::uint64_t bytes_per_node = 512;
  std::uint64_t memory = 0;                   // [bytes] this process may use; 0: machine_memory().limit
};

} // namespace hemuro::input
