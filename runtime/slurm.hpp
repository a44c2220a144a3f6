#pragma once
// A batch as a Slurm job array (`hemuro batch --slurm`): the script it writes as OUT/sweep.sbatch (task
// K runs shard K+1 of N with --resume, so that a task submitted again redoes only what it had not
// finished; usable by hand: `sbatch OUT/sweep.sbatch`), the memory a task asks for, and what squeue and
// scontrol say of the array's tasks. Running them is the command line's (cli/slurm_session.hpp); any
// other scheduler runs the same `hemuro batch ... --shard I/N`.

#include "config/scenario.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::runtime {

struct SlurmJob {
  std::string name;                   // the job's name
  std::size_t shards = 4;             // array tasks 0 to shards - 1
  unsigned cpus = 1;                  // per task: the batch's --jobs
  std::size_t memory_mb = 0;          // per task
  std::string time;                   // --time, "" = the partition's default
  std::string partition;              // "" = the default partition
  std::filesystem::path out;          // the batch's folder, absolute
  std::filesystem::path workdir;      // where the command runs, absolute
  std::vector<std::string> command;   // hemuro batch ... (absolute paths), without --shard, --resume, --out, --jobs
};

std::string sbatch_script(const SlurmJob& job);

// <out>/slurm/<job>_<task>.out: what a task printed.
std::filesystem::path task_log(const std::filesystem::path& out, const std::string& job_id, std::size_t task);

// What a task of `jobs` runs at a time may need [MB], from the scenario as loaded with a configuration's
// values: 1.5 x (64 MB for the process, + 64 MB for a world with geometry, + per run 8 MB, 1 MB a robot
// (12 MB with geometry: grids and distance fields), 0.2 MB a mission), rounded up to 64 MB.
std::size_t task_memory_mb(const config::Scenario& scenario, unsigned jobs);

// A task of an array as squeue (`squeue -h -r -j JOB -o '%i %T'`) or scontrol (`scontrol -o show job JOB`) says.
struct ArrayTask {
  std::size_t task = 0;
  std::string state;                  // PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, ...
  std::string exit_code;              // scontrol's "1:0" (code:signal); "" from squeue
};
// `sacct -n -P -X -j JOB -o JobID,State,ExitCode`, where the cluster keeps accounting.
std::vector<ArrayTask> parse_squeue(const std::string& text);
std::vector<ArrayTask> parse_scontrol(const std::string& text);
std::vector<ArrayTask> parse_sacct(const std::string& text);

// sbatch --parsable's answer: "123" or "123;cluster". None when it is not a job id.
std::optional<std::string> parse_job_id(const std::string& text);

} // namespace hemuro::runtime
