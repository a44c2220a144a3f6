#pragma once
// Splitting a batch's plan over machines: `hemuro batch ... --shard I/N` runs the runs of shard I.
//
// The partition depends on the plan and N only, so every machine computes the same one. Each run has a
// key (its scenario file's name, the sweep's values and its seed) and a cost (BatchRun::cost: 1, or
// what the sweep file's `cost:` says). Runs are taken by falling cost (equal costs in the order of
// their keys' hashes); each goes to the shard that ranks highest for its key (rendezvous hashing: the
// largest hash of key and shard) among those it still fits into without passing total cost / N, or,
// where it fits none, to the least loaded. So a shard's cost stays within one run of the mean, equal
// costs split evenly (16 runs in 4 shards: 4 each), and when N changes a run moves only where its
// shard is gone, a new shard outranks its own, or its shard has filled up.

#include "runtime/batch_plan.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct Shard {
  std::size_t index = 0;   // from 0
  std::size_t count = 1;
  bool operator==(const Shard&) const = default;
};

// `I/N` with 1 <= I <= N <= 10000. Throws std::invalid_argument naming the text.
Shard parse_shard(const std::string& text);
std::string shard_text(const Shard& shard);     // "2/4"
std::string shard_folder(const Shard& shard);   // "2-of-4": shards/2-of-4/ in the batch's folder

// The shard (from 0) of every run of the plan.
std::vector<std::size_t> assign_shards(const std::vector<BatchRun>& plan, std::size_t count);

} // namespace hemuro::runtime
