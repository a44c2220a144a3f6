#pragma once
// The options of `hemuro batch` and `hemuro compare` that split a sweep over machines.

#include "cli/commands.hpp"

namespace CLI {
class App;
}

namespace hemuro::cli {

// --shard I/N, --resume.
void add_shard_options(CLI::App& command, ShardArgs& args);

// --merge OUT [DIR...], --slurm with --partition, --shards, --time, --wait.
void add_cluster_options(CLI::App& command, BatchArgs& args);

} // namespace hemuro::cli
