#include "cli/batch_options.hpp"

#include <CLI/CLI.hpp>

namespace hemuro::cli {

void add_shard_options(CLI::App& command, ShardArgs& args) {
  command.add_option("--shard", args.shard,
                     "Make only the runs of shard I of N (I/N): a fixed split of the sweep's runs that every machine "
                     "computes alike; writes the run folders and shards/I-of-N/ for --merge");
  command.add_flag("--resume", args.resume,
                   "Keep every run whose folder holds a complete result (run.json) of the same run; make the rest");
}

void add_cluster_options(CLI::App& command, BatchArgs& args) {
  command.add_option("--merge", args.merge,
                     "--merge OUT [DIR...]: the shards found in the DIRs (default: OUT) as one batch in OUT: table.csv "
                     "and the report, once every run of the sweep is there exactly once")
    ->expected(1, -1);
  command.add_flag("--slurm", args.slurm.submit,
                   "Run the sweep as a Slurm job array: write OUT/sweep.sbatch and submit it with sbatch");
  command.add_option("--partition", args.slurm.partition, "With --slurm: the partition (default: the cluster's)");
  command.add_option("--shards", args.slurm.shards, "With --slurm: array tasks, one shard each (default 4)")
    ->check(CLI::Range(1, 10000));
  command.add_option("--time", args.slurm.time, "With --slurm: a task's time limit, as sbatch --time takes it");
  command.add_flag("--wait", args.slurm.wait,
                   "With --slurm: wait for the array, submit its failed tasks once more, then merge");
}

} // namespace hemuro::cli
