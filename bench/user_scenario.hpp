#pragma once
// A scenario file as a user writes one for a large fleet: the empty world, N generic UGVs on a square
// (10 m apart), N / 10 charging stations (at least one per owner) with the default spots, 10 of them
// owning the missions, M missions of the generic UGV's four tasks with goals anywhere on the square,
// arriving uniformly over 600 s, deadline 600 s, and nothing else: every other setting is the
// project's default (offer_to, periods, max_time, outputs). bench_scale runs it through `hemuro run`.

#include <cstdint>
#include <filesystem>
#include <string>

namespace hemuro::bench {

struct UserScenario {
  std::size_t robots = 1000;
  std::size_t missions = 10000;
  std::size_t owners = 10;
  double arrivals_s = 600.0;   // [s] missions arrive uniformly over [0, arrivals_s)
  double deadline_s = 600.0;   // [s] relative
  std::uint64_t seed = 1;      // of the positions, tasks and arrival times
};

// "user_1000x10000"
std::string user_scenario_name(const UserScenario& u);

// Writes the scenario to `file` (its model file named by absolute path, from `models_dir`).
void write_user_scenario(const UserScenario& u, const std::filesystem::path& file, const std::filesystem::path& models_dir);

} // namespace hemuro::bench
