#pragma once
// What `hemuro batch` and `hemuro compare` share: their summaries on the terminal, merging shards
// (--merge) and running a sweep as a Slurm job array (--slurm).

#include "cli/commands.hpp"
#include "report/batch_report.hpp"
#include "report/compare_report.hpp"
#include "runtime/batch_plan.hpp"
#include "runtime/batch_table.hpp"

#include <filesystem>
#include <vector>

namespace hemuro::cli {

// The batch's summary table; returns the exit code: 0, or 2 where missions were lost or left unfinished.
int print_batch_summary(const report::BatchFacts& facts, const std::vector<runtime::BatchConfiguration>& configurations,
                        const std::filesystem::path& out);

void print_comparison(const report::Comparison& comparison, const std::filesystem::path& out);

// `hemuro batch --merge OUT DIR...`: 1 with the problems named when the shards do not make one sweep.
int merge_batch(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs);

// `hemuro batch ... --slurm`: writes OUT/sweep.sbatch and submits it; with --wait, waits, submits the
// failed tasks once more and merges.
int run_on_slurm(const BatchArgs& args, const std::vector<runtime::BatchRun>& plan, const std::filesystem::path& out);

} // namespace hemuro::cli
