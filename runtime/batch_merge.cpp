#include "runtime/batch_merge.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace hemuro::runtime {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t max_problems_named = 30;

std::vector<MergedShard> find_shards(const std::vector<fs::path>& dirs) {
  std::vector<MergedShard> shards;
  std::set<fs::path> seen;
  auto add = [&](const fs::path& folder, const fs::path& batch_dir) {
    if (!seen.insert(fs::weakly_canonical(folder)).second) return;
    shards.push_back({folder, batch_dir, read_manifest(folder)});
  };
  for (const auto& dir : dirs) {
    if (!fs::is_directory(dir)) throw MergeError(dir.string() + ": no such folder");
    if (fs::exists(dir / "shard.json")) {
      add(dir, (dir / ".." / "..").lexically_normal());
      continue;
    }
    std::vector<fs::path> found;
    if (fs::is_directory(dir / "shards"))
      for (const auto& entry : fs::directory_iterator(dir / "shards"))
        if (fs::exists(entry.path() / "shard.json")) found.push_back(entry.path());
    if (found.empty())
      throw MergeError(dir.string() + ": holds no shard of a batch (no shard.json in it or in " +
                       (dir / "shards").string() + "/*/)");
    std::sort(found.begin(), found.end());
    for (const auto& f : found) add(f, dir);
  }
  return shards;
}

std::string run_name(std::size_t index, const PlannedRun& run) {
  return "run " + std::to_string(index + 1) + " (" + run.folder + ")";
}

} // namespace

RecordSource MergedBatch::records() const {
  return [this](const RecordVisitor& visit) {
    for (const auto& folder : run_folders) {
      auto record = read_record(folder);
      if (!record) throw MergeError(record_file(folder).string() + ": gone or damaged during the merge");
      record->folder = fs::relative(folder, out).generic_string();
      visit(*record);
    }
  };
}

const MergedShard& MergedBatch::first_shard() const {
  for (const auto& s : shards)
    for (std::size_t i = 0; i < s.manifest.plan.size(); ++i)
      if (s.manifest.plan[i].shard == s.manifest.shard.index) {
        if (i == 0) return s;
        break;
      }
  throw MergeError("no shard holds run 1");
}

MergedBatch merge_shards(const fs::path& out, const std::vector<fs::path>& dirs) {
  MergedBatch merged;
  merged.out = fs::absolute(out).lexically_normal();
  merged.shards = find_shards(dirs);
  const auto& first = merged.shards.front();
  const auto& reference = first.manifest;
  for (const auto& s : merged.shards) {
    const auto& m = s.manifest;
    const std::string which = s.folder.string() + " (shard " + shard_text(m.shard) + ")";
    const std::string theirs = first.folder.string() + " (shard " + shard_text(reference.shard) + ")";
    if (m.version != reference.version)
      throw MergeError("cannot merge: " + which + " was made by hemuro " + m.version + ", " + theirs + " by hemuro " +
                       reference.version);
    if (m.kind != reference.kind)
      throw MergeError("cannot merge: " + which + " is a shard of a " + m.kind + ", " + theirs + " of a " + reference.kind);
    if (m.sweep_digest != reference.sweep_digest || m.plan.size() != reference.plan.size())
      throw MergeError("cannot merge: " + which + " and " + theirs +
                       " are shards of different sweeps (sweep digests " + m.sweep_digest + " and " +
                       reference.sweep_digest + "): their sweeps, scenario files or seeds differ");
  }
  merged.kind = reference.kind;
  merged.sweep_digest = reference.sweep_digest;
  merged.allocators = reference.allocators;

  const auto& plan = reference.plan;
  std::vector<std::vector<const MergedShard*>> claims(plan.size());
  for (const auto& s : merged.shards)
    for (std::size_t i = 0; i < plan.size(); ++i)
      if (s.manifest.plan[i].shard == s.manifest.shard.index) claims[i].push_back(&s);

  std::vector<std::string> problems;
  std::size_t missing = 0, doubled = 0;
  merged.run_folders.resize(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (claims[i].empty()) {
      ++missing;
      problems.push_back(run_name(i, plan[i]) + ": missing; no shard given holds it (it is in shard " +
                         shard_text({plan[i].shard, reference.shard.count}) + ")");
      continue;
    }
    if (claims[i].size() > 1) {
      ++doubled;
      std::string where;
      for (const auto* s : claims[i]) where += (where.empty() ? "" : " and ") + s->folder.string();
      problems.push_back(run_name(i, plan[i]) + ": doubled; in " + where);
      continue;
    }
    const auto& s = *claims[i].front();
    const auto folder = s.batch_dir / plan[i].folder;
    const auto record = read_record(folder);
    if (!record || record->identity != plan[i].identity) {
      ++missing;
      problems.push_back(run_name(i, plan[i]) + ": missing; shard " + shard_text(s.manifest.shard) + " in " +
                         s.batch_dir.string() + " has no complete result for it (" +
                         (record ? "its run.json is of another run" : "no run.json: the run did not finish") + ")");
      continue;
    }
    merged.run_folders[i] = fs::absolute(folder).lexically_normal();
  }
  if (!problems.empty()) {
    std::string text = "cannot merge: of " + std::to_string(plan.size()) + " runs, " + std::to_string(missing) +
                       " missing and " + std::to_string(doubled) + " doubled";
    for (std::size_t k = 0; k < problems.size() && k < max_problems_named; ++k) text += "\n  " + problems[k];
    if (problems.size() > max_problems_named)
      text += "\n  ... and " + std::to_string(problems.size() - max_problems_named) + " more";
    throw MergeError(text);
  }
  return merged;
}

} // namespace hemuro::runtime
