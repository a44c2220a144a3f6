#pragma once
// The scenario bench_remote runs across processes, written as a file, since every node loads it:
// generic UGVs on a grid in an empty world, one owner (station S0 on the world node) and waves of
// missions, one per robot in each wave, every wave offered at once, the next one only once the robots
// are free again. Each mission is a measureTemperature at a seeded point of the grid's area.

#include <cstddef>
#include <filesystem>
#include <string>

namespace hemuro::bench {

struct RemoteSetup {
  std::size_t robots = 32;
  std::size_t waves = 11;
  double first_wave = 5.0;   // [s] simulated: the owners have started (the world node starts them ~0.2 s in)
  double wave_gap = 60.0;    // [s] simulated between waves: longer than any mission of the area
  std::uint32_t offer_to = 4;
  std::string allocator = "joint";
  double status_period = 1.0;  // [s] simulated
  std::uint64_t seed = 7;

  std::size_t missions() const { return robots * waves; }
  double wave_at(std::size_t wave) const { return first_wave + wave_gap * static_cast<double>(wave); }
};

// Writes DIR/bench_remote.yaml (its model from `models_dir`) and returns its path.
std::filesystem::path write_remote_scenario(const std::filesystem::path& dir, const std::filesystem::path& models_dir,
                                            const RemoteSetup& setup);

// The wave of a mission id the file gives ("W3-17": 3).
std::size_t wave_of(const std::string& mission);

} // namespace hemuro::bench
