#pragma once
// `hemuro batch --merge OUT DIR...`: shards of one sweep, made on any machines, as one batch. Each DIR
// is a batch folder holding shards/<I-of-N>/shard.json (the shards that wrote into it), or one such
// shard folder. The shards must be of the same kind, hemuro version and sweep digest, and together
// hold every run of the sweep exactly once, each with a complete record (run.json); otherwise the
// merge is refused, naming every run that is missing or doubled and why.

#include "runtime/batch_manifest.hpp"
#include "runtime/batch_table.hpp"

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hemuro::runtime {

class MergeError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct MergedShard {
  std::filesystem::path folder;      // shards/<I-of-N>
  std::filesystem::path batch_dir;   // where its runs/ are
  ShardManifest manifest;
};

struct MergedBatch {
  std::string kind;
  std::string sweep_digest;
  std::vector<std::string> allocators;             // compare's
  std::vector<MergedShard> shards;                 // as found, in the order of the folders given
  std::vector<std::filesystem::path> run_folders;  // each run's, in plan order
  std::filesystem::path out;

  // Every run's record, read from its folder when visited, with its folder relative to `out`.
  RecordSource records() const;
  // The shard that made run 1 (compare: the one that solved the baseline).
  const MergedShard& first_shard() const;
};

// Throws MergeError listing every problem.
MergedBatch merge_shards(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs);

} // namespace hemuro::runtime
