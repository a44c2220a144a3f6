#pragma once
// `hemuro check SCENARIO --plan FILE`: one self-contained page of where the scenario's robots can go,
// so that goals can be placed in a world without a waypoints file. Per ground robot model, the
// occupancy grid its body plans on (physics/free_space.hpp), top down with a metre grid: the free
// space its robots reach from their starts, free space cut off from them, the margin too close to
// the geometry for its footprint, the geometry; every named position, robot start, charging spot and
// mission goal on it, named; and a table of every named position with what each model makes of it.
// The problems `hemuro check` found (runtime/work_check.hpp) come first.

#include "runtime/prepared_run.hpp"
#include "runtime/work_check.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hemuro::report {

std::string plan_page(const runtime::PreparedRun& run, const std::vector<runtime::WorkProblem>& problems);

// Throws std::runtime_error naming the file when it cannot be written.
void write_plan_page(const std::filesystem::path& file, const runtime::PreparedRun& run,
                     const std::vector<runtime::WorkProblem>& problems);

} // namespace hemuro::report
