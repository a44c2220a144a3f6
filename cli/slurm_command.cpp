// `hemuro batch ... --slurm`: the sweep as a Slurm job array. hemuro schedules nothing itself: sbatch
// queues the array (runtime/slurm.hpp writes its script), squeue says when its tasks have ended, a
// task's shard folder says whether it finished (shards/<I-of-N>/shard.json complete, of this sweep),
// scontrol or sacct say how it ended.

#include "cli/sweep_commands.hpp"

#include "config/scenario_file.hpp"
#include "runtime/batch_identity.hpp"
#include "runtime/batch_manifest.hpp"
#include "runtime/outputs.hpp"
#include "runtime/slurm.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

namespace hemuro::cli {

namespace {

namespace fs = std::filesystem;

struct Ran {
  int exit_code = -1;   // -1: it could not be started
  std::string output;   // stdout and stderr
};

// Runs a program found on PATH with its output captured.
Ran run_program(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  Ran ran;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;) ran.output.append(buffer, static_cast<std::size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ran.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return ran;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

fs::path this_program() {
  char path[4096];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  if (n <= 0) throw std::runtime_error("cannot find the hemuro program's own path (/proc/self/exe)");
  return std::string(path, static_cast<std::size_t>(n));
}

std::string absolute(const std::string& file) { return fs::absolute(file).lexically_normal().string(); }

// hemuro batch with the sweep as given, its files made absolute so that the script works from anywhere.
std::vector<std::string> batch_command_line(const BatchArgs& args) {
  std::vector<std::string> c{this_program().string(), "batch"};
  for (const auto& s : args.scenarios) c.push_back(absolute(s));
  if (!args.sweep_file.empty()) c.insert(c.end(), {"--sweep-file", absolute(args.sweep_file)});
  for (const auto& s : args.sweeps) c.insert(c.end(), {"--sweep", s});
  if (!args.seeds.empty()) c.insert(c.end(), {"--seeds", args.seeds});
  return c;
}

// The largest need of any configuration of the sweep (each loaded, so that a bad value stops here, not on a node).
std::size_t memory_per_task(const std::vector<runtime::BatchRun>& plan, unsigned jobs) {
  std::set<std::pair<std::string, config::ParameterSettings>> seen;
  std::size_t mb = 0;
  for (const auto& run : plan)
    if (seen.insert({run.scenario_file, run.settings}).second)
      mb = std::max(mb, runtime::task_memory_mb(config::load_scenario(run.scenario_file, run.settings), jobs));
  return mb;
}

std::string submit(const fs::path& script, const std::string& array) {
  std::vector<std::string> argv{"sbatch", "--parsable"};
  if (!array.empty()) argv.push_back("--array=" + array);
  argv.push_back(script.string());
  const auto ran = run_program(argv);
  if (ran.exit_code == 127) throw std::runtime_error("sbatch: not found; is Slurm's client installed here (slurm-client)?");
  const auto id = runtime::parse_job_id(ran.output);
  if (ran.exit_code != 0 || !id) throw std::runtime_error("sbatch " + script.string() + " failed: " + trimmed(ran.output));
  return *id;
}

// Polls squeue until none of the job's tasks is queued or running, saying what changes.
void wait_for(const std::string& job) {
  std::string last;
  for (int polls = 0;; ++polls) {
    const auto ran = run_program({"squeue", "-h", "-r", "-j", job, "-o", "%i %T"});
    // squeue forgets a job soon after its end, and then calls its id invalid.
    const auto tasks = ran.exit_code == 0 ? runtime::parse_squeue(ran.output) : std::vector<runtime::ArrayTask>{};
    if (tasks.empty()) return;
    std::map<std::string, std::size_t> by_state;
    for (const auto& t : tasks) ++by_state[t.state];
    std::string now;
    for (const auto& [state, n] : by_state) now += (now.empty() ? "" : ", ") + std::to_string(n) + " " + state;
    if (now != last) std::printf("  job %s: %s\n", job.c_str(), now.c_str());
    std::fflush(stdout);
    last = now;
    std::this_thread::sleep_for(std::chrono::milliseconds(std::min(10000, 500 + 250 * polls)));
  }
}

// How each task of the job ended, from sacct where the cluster keeps accounting, else from scontrol.
std::map<std::size_t, runtime::ArrayTask> endings(const std::string& job) {
  auto ran = run_program({"sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State,ExitCode"});
  auto tasks = ran.exit_code == 0 ? runtime::parse_sacct(ran.output) : std::vector<runtime::ArrayTask>{};
  if (tasks.empty()) {
    ran = run_program({"scontrol", "-o", "show", "job", job});
    if (ran.exit_code == 0) tasks = runtime::parse_scontrol(ran.output);
  }
  std::map<std::size_t, runtime::ArrayTask> out;
  for (const auto& t : tasks) out[t.task] = t;
  return out;
}

bool shard_complete(const fs::path& out, const runtime::Shard& shard, const std::string& digest) {
  try {
    const auto m = runtime::read_manifest(runtime::shard_dir(out, shard));
    return m.complete && m.sweep_digest == digest;
  } catch (const std::runtime_error&) {
    return false;
  }
}

std::vector<std::size_t> unfinished_tasks(const fs::path& out, std::size_t shards, const std::string& digest) {
  std::vector<std::size_t> tasks;
  for (std::size_t k = 0; k < shards; ++k)
    if (!shard_complete(out, {k, shards}, digest)) tasks.push_back(k);
  return tasks;
}

std::string task_list(const std::vector<std::size_t>& tasks) {
  std::string s;
  for (const auto t : tasks) s += (s.empty() ? "" : ",") + std::to_string(t);
  return s;
}

// Shard folders of another split or another sweep would make the merge refuse this one's.
void remove_other_shards(const fs::path& out, std::size_t shards, const std::string& digest) {
  if (!fs::is_directory(out / "shards")) return;
  for (const auto& entry : fs::directory_iterator(out / "shards")) {
    bool ours = false;
    try {
      const auto m = runtime::read_manifest(entry.path());
      ours = m.shard.count == shards && m.sweep_digest == digest;
    } catch (const std::runtime_error&) {
    }
    if (!ours) {
      std::printf("  removing %s: a shard of another sweep or split (its runs' folders stay)\n", entry.path().c_str());
      fs::remove_all(entry.path());
    }
  }
}

} // namespace

int run_on_slurm(const BatchArgs& args, const std::vector<runtime::BatchRun>& plan, const fs::path& given_out) {
  const fs::path out = fs::absolute(given_out).lexically_normal();
  const std::size_t shards = args.slurm.shards;
  const std::string digest = runtime::sweep_digest(runtime::run_identities(plan));
  runtime::SlurmJob job;
  job.name = "hemuro-" + out.filename().string();
  job.shards = shards;
  job.cpus = args.jobs ? args.jobs : 1;
  job.memory_mb = memory_per_task(plan, job.cpus);
  job.time = args.slurm.time;
  job.partition = args.slurm.partition;
  job.out = out;
  job.workdir = fs::current_path();
  job.command = batch_command_line(args);
  fs::create_directories(out / "slurm");
  remove_other_shards(out, shards, digest);
  const fs::path script = out / "sweep.sbatch";
  runtime::write_output(script, runtime::sbatch_script(job));
  fs::permissions(script, fs::perms::owner_exec, fs::perm_options::add);
  std::printf("Wrote %s: %zu runs in a job array of %zu tasks, %u CPU(s) and %zu MB each\n", script.c_str(), plan.size(),
              shards, job.cpus, job.memory_mb);
  std::string id = submit(script, "");
  std::ofstream(out / "slurm" / "jobs", std::ios::app) << id << "\n";
  std::printf("Submitted job %s (tasks 0-%zu; task K runs shard K+1/%zu); their output: %s/slurm/%s_K.out\n", id.c_str(),
              shards - 1, shards, out.c_str(), id.c_str());
  if (!args.slurm.wait) {
    std::printf("Follow it with: squeue -r -j %s\nWhen it has ended: hemuro batch --merge %s\n", id.c_str(), out.c_str());
    return 0;
  }
  std::fflush(stdout);
  std::vector<std::string> jobs{id};
  wait_for(id);
  auto unfinished = unfinished_tasks(out, shards, digest);
  if (!unfinished.empty()) {
    const auto ended = endings(id);
    for (const auto k : unfinished) {
      const auto it = ended.find(k);
      std::printf("  task %zu (shard %zu/%zu) ended %s without finishing its shard; submitting it once more\n", k, k + 1,
                  shards, it == ended.end() ? "(state unknown)" : (it->second.state + " " + it->second.exit_code).c_str());
    }
    id = submit(script, task_list(unfinished));
    std::ofstream(out / "slurm" / "jobs", std::ios::app) << id << "\n";
    std::printf("Submitted job %s: tasks %s again, resuming their shards\n", id.c_str(), task_list(unfinished).c_str());
    std::fflush(stdout);
    jobs.push_back(id);
    wait_for(id);
    unfinished = unfinished_tasks(out, shards, digest);
  }
  if (!unfinished.empty()) {
    const auto ended = endings(id);
    std::fprintf(stderr, "hemuro: %zu task(s) of the array failed twice:\n", unfinished.size());
    for (const auto k : unfinished) {
      const auto it = ended.find(k);
      std::fprintf(stderr, "  task %zu (shard %zu/%zu): %s; its output: %s and %s\n", k, k + 1, shards,
                   it == ended.end() ? "state unknown" : (it->second.state + " " + it->second.exit_code).c_str(),
                   runtime::task_log(out, jobs.front(), k).c_str(), runtime::task_log(out, id, k).c_str());
    }
    std::fprintf(stderr, "What is missing: hemuro batch --merge %s\n", out.c_str());
    return 1;
  }
  return merge_batch(out, {out});
}

} // namespace hemuro::cli
