#pragma once
// shards/<I-of-N>/shard.json: what a shard of a batch is and how far it got. Written when the shard
// starts (complete: false) and again when it ends; `hemuro batch --merge` reads it to check that shards
// belong to the same sweep (kind, version, digest) and to know every run of the sweep, so that it can
// name what is missing.

#include "runtime/shards.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct PlannedRun {
  std::string identity;   // batch_identity.hpp
  std::string folder;     // relative to the batch's folder
  std::size_t shard = 0;  // from 0, under the manifest's shard count
};

struct ShardManifest {
  std::string kind = "batch";            // "batch" or "compare"
  std::string version;                   // hemuro's
  std::string sweep_digest;
  Shard shard;
  std::vector<PlannedRun> plan;          // every run of the sweep, in plan order
  std::vector<std::string> allocators;   // compare: in the order of its table
  bool complete = false;                 // every run of the shard has its run.json
  std::size_t made = 0, resumed = 0;     // runs made by this shard's process, runs it found complete
  unsigned jobs = 0;
  double prepare_wall_s = 0.0, wall_s = 0.0;
  std::size_t world_loads = 0, urdf_loads = 0;
};

// <batch folder>/shards/<I-of-N>.
std::filesystem::path shard_dir(const std::filesystem::path& batch_dir, const Shard& shard);

// shard.json, through a temporary file and a rename; throws std::runtime_error naming the file.
void write_manifest(const std::filesystem::path& shard_folder, const ShardManifest& manifest);
// Throws std::runtime_error naming the file when it is missing or not a manifest.
ShardManifest read_manifest(const std::filesystem::path& shard_folder);

} // namespace hemuro::runtime
