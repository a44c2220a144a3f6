#pragma once
// Who a run and a sweep are, so that results made elsewhere or earlier can be trusted: a run's
// identity (hemuro's version, the bytes of its scenario file and of the files it extends, the sweep's
// values and its seed) decides whether `--resume` may keep its folder; a sweep's digest (the version
// and every run's identity, in plan order) decides whether shards may be merged. 16 hex digits each.

#include "runtime/batch_plan.hpp"

#include <string>
#include <vector>

namespace hemuro::runtime {

std::string hemuro_version();   // "0.1.0"

// The bytes of the scenario file and of every file it `extends:`, in that order. Throws
// config::ConfigError naming a file that cannot be read.
std::string scenario_files_digest(const std::string& scenario_file);

std::string run_identity(const BatchRun& run, const std::string& files_digest);

// One identity per run of the plan (each scenario file read once).
std::vector<std::string> run_identities(const std::vector<BatchRun>& plan);

std::string sweep_digest(const std::vector<std::string>& identities);

} // namespace hemuro::runtime
