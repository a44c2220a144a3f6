#pragma once
// Runs independent jobs on a few threads of this process (batch sweeps, chaos
// campaigns): each job is one whole run with its own actor system, sharing
// only immutable data with the others.

#include <cstddef>
#include <functional>

namespace hemuro::runtime {

// Calls job(i) for every i in [0, count), on up to `jobs` threads (0: the
// number of cores). Jobs start in index order. Returns when all have ended;
// rethrows the first exception a job threw, after the others have ended.
void for_each_parallel(std::size_t count, unsigned jobs, const std::function<void(std::size_t)>& job);

unsigned default_jobs();

} // namespace hemuro::runtime
