#include "runtime/slurm.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hemuro::runtime {

namespace {

// One word for bash: in single quotes, each ' as '\''.
std::string quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string{"'\\''"} : std::string{c};
  return out + "'";
}

std::optional<std::size_t> number(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9) return std::nullopt;
  return std::stoul(text);
}

std::string field(const std::string& line, const std::string& key) {
  const auto at = line.find(" " + key + "=");
  if (at == std::string::npos) return {};
  const auto start = at + key.size() + 2;
  return line.substr(start, line.find(' ', start) - start);
}

} // namespace

std::string sbatch_script(const SlurmJob& job) {
  const std::string out = job.out.string();
  std::string s = "#!/bin/bash\n"
                  "# hemuro batch as a Slurm job array: task K runs shard K+1 of " +
                  std::to_string(job.shards) +
                  ", resuming what an earlier attempt of it finished.\n"
                  "# Written by hemuro batch --slurm; submit it by hand with: sbatch " +
                  (job.out / "sweep.sbatch").string() +
                  "\n"
                  "# When every task has ended: hemuro batch --merge " +
                  out + "\n";
  s += "#SBATCH --job-name=" + job.name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(job.shards - 1) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(job.cpus) + "\n";
  s += "#SBATCH --mem=" + std::to_string(job.memory_mb) + "M\n";
  if (!job.time.empty()) s += "#SBATCH --time=" + job.time + "\n";
  if (!job.partition.empty()) s += "#SBATCH --partition=" + job.partition + "\n";
  s += "#SBATCH --chdir=" + job.workdir.string() + "\n";
  s += "#SBATCH --output=" + (job.out / "slurm" / "%A_%a.out").string() + "\n";
  s += "set -eu\n";
  s += "shard=$((SLURM_ARRAY_TASK_ID + 1))/" + std::to_string(job.shards) + "\n";
  s += "echo \"hemuro: shard $shard on $(hostname), job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\"\n";
  s += "exec";
  for (std::size_t i = 0; i < job.command.size(); ++i)
    s += " " + (i == 0 ? "\"${HEMURO:-" + job.command[0] + "}\"" : quoted(job.command[i]));
  s += " --shard \"$shard\" --resume --out " + quoted(out) + " --jobs " + std::to_string(job.cpus) + " --quiet\n";
  return s;
}

std::filesystem::path task_log(const std::filesystem::path& out, const std::string& job_id, std::size_t task) {
  return out / "slurm" / (job_id + "_" + std::to_string(task) + ".out");
}

std::size_t task_memory_mb(const config::Scenario& scenario, unsigned jobs) {
  const bool geometry = scenario.world.kind != "empty";
  const double per_run = 8.0 + (geometry ? 12.0 : 1.0) * static_cast<double>(scenario.robots.size()) +
                         0.2 * static_cast<double>(scenario.missions.size());
  const double mb = 1.5 * (64.0 + (geometry ? 64.0 : 0.0) + std::max(1u, jobs) * per_run);
  return static_cast<std::size_t>(std::ceil(mb / 64.0)) * 64;
}

std::vector<ArrayTask> parse_squeue(const std::string& text) {
  std::vector<ArrayTask> tasks;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string id, state;
    if (!(words >> id >> state)) continue;
    const auto underscore = id.find('_');
    if (underscore == std::string::npos) continue;
    if (const auto task = number(id.substr(underscore + 1))) tasks.push_back({*task, state, ""});
  }
  return tasks;
}

std::vector<ArrayTask> parse_scontrol(const std::string& text) {
  std::vector<ArrayTask> tasks;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = " " + line;
    const auto task = number(field(line, "ArrayTaskId"));
    if (!task) continue;
    tasks.push_back({*task, field(line, "JobState"), field(line, "ExitCode")});
  }
  std::sort(tasks.begin(), tasks.end(), [](const ArrayTask& a, const ArrayTask& b) { return a.task < b.task; });
  return tasks;
}

std::vector<ArrayTask> parse_sacct(const std::string& text) {
  std::vector<ArrayTask> tasks;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const auto bar = line.find('|'), bar2 = line.find('|', bar + 1);
    if (bar == std::string::npos || bar2 == std::string::npos) continue;
    const std::string id = line.substr(0, bar);
    const auto underscore = id.find('_');
    if (underscore == std::string::npos) continue;
    const auto task = number(id.substr(underscore + 1));
    if (!task) continue;
    // "CANCELLED by 0" is one state.
    const std::string state = line.substr(bar + 1, bar2 - bar - 1);
    tasks.push_back({*task, state.substr(0, state.find(' ')), line.substr(bar2 + 1)});
  }
  return tasks;
}

std::optional<std::string> parse_job_id(const std::string& text) {
  std::string id = text.substr(0, text.find_first_of(";\n"));
  if (!number(id)) return std::nullopt;
  return id;
}

} // namespace hemuro::runtime
